<?xml version="1.0" encoding="utf-8"?>
<!-- Written by the packager (cargo run -p fmu) from fmu/src/rig.rs, the one description of the rig: edit that, not this file. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="TopDrive" source="../TopDrive.fmu">
      <InitialValues>
        <InitialValue variable="controller"><String value="stiff_pi"/></InitialValue>
        <InitialValue variable="speed_setpoint"><Real value="3.141592653589793"/></InitialValue>
        <InitialValue variable="surface_torque"><Real value="6733"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="Drillstring" source="../Drillstring.fmu">
      <InitialValues>
        <InitialValue variable="top_drive_speed"><Real value="3.141592653589793"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="TopDrive" name="quill"/>
      <VariableGroup simulator="Drillstring" name="top"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
