<?xml version="1.0" encoding="UTF-8"?>
<!-- Drillstring's OSP-IS model description: its units and variable groups, for libcosim's VariableGroupConnection (rig/OspSystemStructure.xml). The string's top is an angular mechanical port: the top drive's speed in, the torque the string takes out. The variables and units are those of modelDescription/modelDescription.xml; the packager checks them against it. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalPort name="top">
      <Torque name="top_torque"><Variable ref="surface_torque" unit="N.m"/></Torque>
      <AngularVelocity name="top_speed"><Variable ref="top_drive_speed" unit="rad/s"/></AngularVelocity>
    </AngularMechanicalPort>
    <AngularVelocity name="bit_speed"><Variable ref="bit_angular_velocity" unit="rad/s"/></AngularVelocity>
    <Torque name="bit_torque"><Variable ref="torque_on_bit" unit="N.m"/></Torque>
    <Force name="weight_on_bit"><Variable ref="weight_on_bit" unit="N"/></Force>
    <Force name="hook_load"><Variable ref="hook_load" unit="N"/></Force>
    <LinearVelocity name="rop"><Variable ref="rop" unit="m/s"/></LinearVelocity>
  </VariableGroups>
</OspModelDescription>
