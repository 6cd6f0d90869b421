<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of truth for TopDrive's FMI interface: topdrive/build.rs generates the value-reference table from this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="TopDrive" guid="{b19d5a94-3d20-4a7b-8599-909e894f3b7a}"
  description="Rig top drive: a motor inertia with a torque-limited speed controller (stiff PI, SoftTorque, ZTorque), speed out to the drillstring, the string's surface torque back"
  generationTool="drillstring build tooling" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TopDrive" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="rpm" factor="9.549296585513721"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: bad input, calls in the wrong state, failures"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusDiscard" description="steps that could not be completed"/>
    <Category name="logEvents" description="initialization and state changes"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="speed_setpoint" valueReference="1" causality="input" variability="continuous" description="the driller's top-drive speed setpoint">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="6.283185307179586"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="surface_torque" valueReference="2" causality="input" variability="continuous" description="the torque the string takes from the top drive (Drillstring.surface_torque); its value at initialization sets the controller's integral, so the drive starts in steady rotation">
      <Real unit="N.m" displayUnit="kN.m" start="0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="top_drive_speed" valueReference="10" causality="output" variability="continuous" initial="calculated" description="the drive's (quill's) angular speed, to Drillstring.top_drive_speed">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="motor_torque" valueReference="11" causality="output" variability="continuous" initial="calculated" description="the motor's torque on the drive, within plus or minus max_torque">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="controller" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="speed controller: stiff_pi (a stiff PI speed loop, kp and ki), soft_torque (Kyllingstad and Nessjoen's tuned PI: P = impedance, I = stick_slip_frequency^2 inertia), ztorque (torque feedback making the drive an impedance-matched damper: apparent_inertia, P = impedance, I = stick_slip_frequency^2 apparent_inertia)">
      <String start="stiff_pi"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="inertia" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="the drive's rotating inertia referred to the quill (motor through the gearbox)">
      <Real unit="kg.m2" min="1" max="100000" start="2000"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="max_torque" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="the motor's torque limit, in either direction">
      <Real unit="N.m" displayUnit="kN.m" min="1" max="1000000" start="60000"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="kp" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="stiff_pi: proportional gain on the speed error">
      <Real unit="N.m.s/rad" min="0" max="10000000" start="20000"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="ki" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="stiff_pi: integral gain on the angle error">
      <Real unit="N.m/rad" min="0" max="10000000" start="40000"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="impedance" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="soft_torque, ztorque: the string's torsional characteristic impedance J_p sqrt(G rho) the drive is matched to (default: the paper's 149.2 x 129.9 mm drill pipe)">
      <Real unit="N.m.s/rad" min="1" max="100000" start="521.1"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="stick_slip_frequency" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="soft_torque, ztorque: the design frequency, where the drive's reflection of torsional waves vanishes (default: the paper's string's lowest torsional frequency, top clamped)">
      <Real unit="rad/s" min="0.01" max="100" start="0.625"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="apparent_inertia" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="ztorque: the inertia the drive shows the string once the torque feedback has compensated the rest">
      <Real unit="kg.m2" min="0.1" max="100000" start="100"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="1 2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1"/>
      <Unknown index="4" dependencies="1 2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
