<?xml version="1.0" encoding="UTF-8"?>
<!-- TopDrive's OSP-IS model description: its units and variable groups, for libcosim's VariableGroupConnection (rig/OspSystemStructure.xml). The quill is an angular mechanical port: the string's torque in, the drive's speed out. The variables and units are those of topdrive/modelDescription.xml; the packager checks them against it. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalPort name="quill">
      <Torque name="quill_torque"><Variable ref="surface_torque" unit="N.m"/></Torque>
      <AngularVelocity name="quill_speed"><Variable ref="top_drive_speed" unit="rad/s"/></AngularVelocity>
    </AngularMechanicalPort>
    <AngularVelocity name="speed_setpoint"><Variable ref="speed_setpoint" unit="rad/s"/></AngularVelocity>
    <Torque name="motor_torque"><Variable ref="motor_torque" unit="N.m"/></Torque>
  </VariableGroups>
</OspModelDescription>
