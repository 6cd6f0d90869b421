<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of truth for Hydraulics' FMI interface: hydraulics/build.rs generates the value-reference table from this file. docs/hydraulics.md has the equations and the defaults' sources. -->
<fmiModelDescription fmiVersion="2.0" modelName="Hydraulics" guid="{013b4f8e-b2f1-4782-abdb-276699e88f0e}"
  description="The mud circuit of a drilling rig, Kaasa et al. (2012)'s three-state model: pump (standpipe) pressure, annulus (choke) pressure and bit flow, with string and annulus friction, the bit nozzles, hydrostatics and the drilled volume, its geometry from the drillstring's scenario file"
  generationTool="drillstring build tooling" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Hydraulics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/><DisplayUnit name="L/min" factor="60000"/></Unit>
    <Unit name="1"/>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="m/h" factor="3600"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="bar" factor="1e-5"/><DisplayUnit name="MPa" factor="1e-6"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa.s"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: bad input, calls in the wrong state, failures"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusDiscard" description="steps that could not be completed"/>
    <Category name="logEvents" description="initialization and state changes"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="pump_flow_rate" valueReference="1" causality="input" variability="continuous" description="the mud pumps' flow into the standpipe (a pump does not run backwards); its value at initialization sets the steady start">
      <Real unit="m3/s" displayUnit="L/min" min="0" start="0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="choke_opening" valueReference="2" causality="input" variability="continuous" description="the choke's opening z: 0 closed, 1 fully open (the returns leave through choke_constant times z)">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="rop" valueReference="3" causality="input" variability="continuous" description="rate of penetration (Drillstring.rop): the drilled volume rop times the hole's area at the bit enters the annulus as cuttings">
      <Real unit="m/s" displayUnit="m/h" min="0" start="0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="motor_differential_pressure" valueReference="4" causality="input" variability="continuous" description="the pressure drop across a mud motor in the string (0: no motor)">
      <Real unit="Pa" displayUnit="MPa" start="0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="standpipe_pressure" valueReference="10" causality="output" variability="continuous" initial="calculated" description="the pump (standpipe) pressure p_p, gauge">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="bottomhole_pressure" valueReference="11" causality="output" variability="continuous" initial="calculated" description="the annulus pressure at the bit, gauge: choke pressure, annulus friction and the mud's hydrostatic head">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="ecd" valueReference="12" causality="output" variability="continuous" initial="calculated" description="equivalent circulating density: bottomhole_pressure over g times the bit's true vertical depth">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="bit_flow_rate" valueReference="13" causality="output" variability="continuous" initial="calculated" description="the flow through the bit nozzles, from the string into the annulus">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="flow_out" valueReference="14" causality="output" variability="continuous" initial="calculated" description="the return flow through the choke">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="bit_pressure_drop" valueReference="15" causality="output" variability="continuous" initial="calculated" description="the pressure drop across the bit nozzles at bit_flow_rate">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="choke_pressure" valueReference="16" causality="output" variability="continuous" initial="calculated" description="the annulus pressure p_c upstream of the choke, gauge (the back pressure)">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="mud_density" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="the drilling fluid's density, in the string and the annulus (the Drillstring FMU's parameter of the same name: set both alike)">
      <Real unit="kg/m3" min="100" max="3000" start="1200"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="mud_viscosity" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="the mud's (Newtonian, plastic) viscosity, for the laminar friction: f = 16/Re in the string, 24/Re in the annulus">
      <Real unit="Pa.s" min="0" max="10" start="0.02"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="string_bulk_modulus" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="beta_d: the effective bulk modulus of the mud in the string, the pipe's elasticity included">
      <Real unit="Pa" displayUnit="MPa" min="1e6" max="1e11" start="1.5e9"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="annulus_bulk_modulus" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="beta_a: the effective bulk modulus of the mud in the annulus, the casing's and the open hole's elasticity included">
      <Real unit="Pa" displayUnit="MPa" min="1e6" max="1e11" start="1.5e9"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="string_friction_factor" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="the Fanning friction factor of turbulent flow in the string's bore (default: Blasius at 2000 L/min in the paper's drill pipe)">
      <Real unit="1" min="0" max="1" start="0.0067"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="annulus_friction_factor" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="the Fanning friction factor of turbulent flow in the annulus (default: Blasius at 2000 L/min around the paper's drill pipe in its casing)">
      <Real unit="1" min="0" max="1" start="0.0093"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="bit_nozzle_area" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="the bit's total flow area A_n (default: three 12/32 in nozzles)">
      <Real unit="m2" min="1e-6" max="0.1" start="2.1377e-4"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="choke_constant" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="K_c of the choke law q = K_c z sqrt(2 p_c / rho), a flow area (default: a fully open choke passes 2000 L/min of 1200 kg/m3 mud at 1 bar back pressure)">
      <Real unit="m2" min="1e-6" max="1" start="2.582e-3"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="solid_section_bore" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="the bore taken for a string section above the bit that the scenario gives as solid (id 0; the beam model's jar, stabilizers, shock sub): 0 refuses such a section by name (default: the paper's drill collars' 71.44 mm bore)">
      <Real unit="m" min="0" max="1" start="0.07144"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="full_gauge_clearance" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="a string entry at most 3 m long whose OD is within this of the hole's (minor) diameter is full-gauge, a stabilizer: the mud passes between its blades, and its annulus is taken around the OD of the nearest entry above that is not full-gauge (its body); 0: every entry as given (default: 1/4 in, above a stabilizer's under-gauge, below a collar's clearance in its hole)">
      <Real unit="m" min="0" max="0.1" start="0.00635"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="config_file" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="path of the drillstring's scenario JSON file, the source of the volumes, lengths and depths (relative paths: the working directory, then the FMU resources); empty = the default scenario">
      <String start=""/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="string_volume" valueReference="300" causality="calculatedParameter" variability="fixed" initial="calculated" description="V_d: the volume of the string's bore, from config_file">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="annulus_volume" valueReference="301" causality="calculatedParameter" variability="fixed" initial="calculated" description="V_a: the volume between hole and string below the rig floor, from config_file">
      <Real unit="m3"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="bit_tvd" valueReference="302" causality="calculatedParameter" variability="fixed" initial="calculated" description="the bit's true vertical depth below the rig floor, from config_file's survey at bit_depth">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="2"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
