<?xml version="1.0" encoding="utf-8"?>
<!-- The rig for libcosim (libcosimpy: CosimExecution.from_osp_config_file): the same two FMUs, connections and operating point as SystemStructure.ssd. The FMUs are the packager's, in the workspace root. -->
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
    <VariableConnection>
      <Variable simulator="TopDrive" name="top_drive_speed"/>
      <Variable simulator="Drillstring" name="top_drive_speed"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="Drillstring" name="surface_torque"/>
      <Variable simulator="TopDrive" name="surface_torque"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
