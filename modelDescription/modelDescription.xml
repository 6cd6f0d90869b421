<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of truth for the FMI interface: build.rs generates the value-reference table from this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="Drillstring" guid="{3f9d1c64-8a27-4e5b-b1f0-6c2e9d7a4b85}"
  description="Rotary drillstring-wellbore contact dynamics (ANCF beams with torsion, Hertz contact with friction in circular and elliptical holes, bit-rock law, HHT-alpha), after Li et al., Machines 2026"
  generationTool="drillstring build tooling" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Drillstring" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="rpm" factor="9.549296585513721"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N/m^e"/>
    <Unit name="N.s/m^(e+1)"/>
    <Unit name="1"/>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="s/rad"><BaseUnit s="1" rad="-1"/></Unit>
    <Unit name="s2/rad2"><BaseUnit s="2" rad="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/><DisplayUnit name="L/min" factor="60000"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="MPa" factor="1e-6"/></Unit>
    <Unit name="m/N"><BaseUnit kg="-1" s="2"/></Unit>
    <Unit name="B"><DisplayUnit name="GB" factor="1e-9"/></Unit>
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
    <!-- 1 --><ScalarVariable name="top_drive_speed" valueReference="1" causality="input" variability="continuous" description="commanded top-drive angular speed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="6.283185307179586"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="wob_setpoint" valueReference="2" causality="input" variability="continuous" description="the WOB the autodriller holds (and W0 of the prescribed law); no effect on the formation and detournay laws when autodriller is false">
      <Real unit="N" displayUnit="kN" min="0" start="100000"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="block_velocity" valueReference="3" causality="input" variability="continuous" description="feed velocity of the top of the string, positive down, negative pulling up (picking up off bottom), when autodriller is false (ignored by the autodriller); at most max_block_velocity's largest value either way">
      <Real unit="m/s" min="-1" max="1" start="0.0035"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="bit_depth" valueReference="10" causality="output" variability="continuous" initial="calculated" description="measured depth of the bit">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="bit_axial_velocity" valueReference="11" causality="output" variability="continuous" initial="calculated" description="bit velocity along the hole axis, positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="bit_rotation_angle" valueReference="12" causality="output" variability="continuous" initial="calculated" description="bit rotation about its axis since the start">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="bit_angular_velocity" valueReference="13" causality="output" variability="continuous" initial="calculated" description="bit spin rate (below a mud motor: the housing's plus the rotor's)">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="bit_north" valueReference="14" causality="output" variability="continuous" initial="calculated" description="bit centre position north of the rig floor">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="bit_east" valueReference="15" causality="output" variability="continuous" initial="calculated" description="bit centre position east of the rig floor">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="bit_tvd" valueReference="16" causality="output" variability="continuous" initial="calculated" description="bit centre true vertical depth">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="weight_on_bit" valueReference="17" causality="output" variability="continuous" initial="calculated" description="bit-rock axial force">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="torque_on_bit" valueReference="18" causality="output" variability="continuous" initial="calculated" description="bit-rock torque">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="surface_torque" valueReference="19" causality="output" variability="continuous" initial="calculated" description="torque the top drive applies">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="hook_load" valueReference="20" causality="output" variability="continuous" initial="calculated" description="axial force the hook carries">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="max_contact_force" valueReference="21" causality="output" variability="continuous" initial="calculated" description="largest wall contact force along the string, this step">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="max_friction_force" valueReference="22" causality="output" variability="continuous" initial="calculated" description="largest wall friction force along the string, this step">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="max_penetration" valueReference="23" causality="output" variability="continuous" initial="calculated" description="largest penetration of the pipe into the wall along the string, this step">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="sensor1_axial_velocity" valueReference="30" causality="output" variability="continuous" initial="calculated" description="velocity along the hole axis at sensor 1 (md sensor_depth_1), positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="sensor1_lateral_velocity_n1" valueReference="31" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 1 along the path frame normal N1 (north in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="sensor1_lateral_velocity_n2" valueReference="32" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 1 along the path frame normal N2 (east in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="sensor1_angular_velocity" valueReference="33" causality="output" variability="continuous" initial="calculated" description="spin rate at sensor 1">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="sensor2_axial_velocity" valueReference="34" causality="output" variability="continuous" initial="calculated" description="velocity along the hole axis at sensor 2 (md sensor_depth_2), positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="sensor2_lateral_velocity_n1" valueReference="35" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 2 along the path frame normal N1 (north in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="sensor2_lateral_velocity_n2" valueReference="36" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 2 along the path frame normal N2 (east in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="sensor2_angular_velocity" valueReference="37" causality="output" variability="continuous" initial="calculated" description="spin rate at sensor 2">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="sensor3_axial_velocity" valueReference="38" causality="output" variability="continuous" initial="calculated" description="velocity along the hole axis at sensor 3 (md sensor_depth_3), positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="sensor3_lateral_velocity_n1" valueReference="39" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 3 along the path frame normal N1 (north in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="sensor3_lateral_velocity_n2" valueReference="40" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 3 along the path frame normal N2 (east in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="sensor3_angular_velocity" valueReference="41" causality="output" variability="continuous" initial="calculated" description="spin rate at sensor 3">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="sensor4_axial_velocity" valueReference="42" causality="output" variability="continuous" initial="calculated" description="velocity along the hole axis at sensor 4 (md sensor_depth_4), positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="sensor4_lateral_velocity_n1" valueReference="43" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 4 along the path frame normal N1 (north in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="sensor4_lateral_velocity_n2" valueReference="44" causality="output" variability="continuous" initial="calculated" description="lateral velocity at sensor 4 along the path frame normal N2 (east in a vertical hole)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="sensor4_angular_velocity" valueReference="45" causality="output" variability="continuous" initial="calculated" description="spin rate at sensor 4">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="rop" valueReference="50" causality="output" variability="continuous" initial="calculated" description="rate of penetration: the hole bottom's advance over the bit's last revolution by the time it took">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="hole_depth" valueReference="51" causality="output" variability="continuous" initial="calculated" description="measured depth of the hole bottom the bit has cut">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="depth_of_cut" valueReference="52" causality="output" variability="continuous" initial="calculated" description="depth of cut per revolution (detournay: the law's d from the bottom one blade pass back; otherwise the bottom's advance over the last revolution)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="mse" valueReference="53" causality="output" variability="continuous" initial="calculated" description="mechanical specific energy at the bit (Teale): WOB/A + omega TOB/(A ROP), ROP floored at 1 mm/h">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="stick_slip_index" valueReference="54" causality="output" variability="continuous" initial="calculated" description="(omega_max - omega_min)/(2 omega_mean) of the bit speed over the last ssi_window seconds">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="feed_velocity" valueReference="55" causality="output" variability="continuous" initial="calculated" description="downward velocity of the top of the string: the autodriller's command, or block_velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="steps_taken" valueReference="57" causality="output" variability="continuous" initial="calculated" description="internal integrator steps taken since the start">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="bit_on_bottom" valueReference="56" causality="output" variability="discrete" initial="calculated" description="false while the bit is off bottom (bit bounce: WOB = TOB = 0)">
      <Boolean/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="internal_step" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="the integrator's largest step with error control (step_tolerance &gt; 0), its fixed step without (0.1 ms is the paper's)">
      <Real unit="s" min="1e-7" max="0.01" start="1e-3"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="step_tolerance" valueReference="139" causality="parameter" variability="fixed" initial="exact" description="local velocity error tolerance per step of error-controlled steps (m/s or rad/s: h |gamma - 1/2| |change of acceleration|); 0: fixed steps of internal_step">
      <Real unit="1" min="0" max="1" start="5e-5"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="contact_stiffness" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Hertz contact stiffness k of F = k delta^e + (c + c_HC delta^e) d(delta)/dt">
      <Real unit="N/m^e" min="0" max="1e12" start="5e6"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="contact_exponent" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Hertz contact exponent e">
      <Real unit="1" min="1" max="3" start="1.5"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="contact_damping" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="contact damping c">
      <Real unit="N.s/m" min="0" max="1e9" start="1000"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="contact_hc_damping" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Hunt-Crossley contact damping c_HC of F = k delta^e + (c + c_HC delta^e) d(delta)/dt: damping that grows with the indentation, no force jump at first touch (0: the paper's law)">
      <Real unit="N.s/m^(e+1)" min="0" max="1e15" start="0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="friction_coefficient" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Coulomb friction coefficient between pipe and wall">
      <Real unit="1" min="0" max="2" start="0.2"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="rayleigh_alpha" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Rayleigh mass-proportional damping">
      <Real unit="1/s" min="0" max="1000" start="0.017"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="rayleigh_beta" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Rayleigh stiffness-proportional damping">
      <Real unit="s" min="0" max="1" start="5e-5"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="hht_alpha" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="HHT-alpha numerical damping parameter">
      <Real unit="1" min="-0.3333333333333333" max="0" start="-0.3"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="bit_kf" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="formation contact stiffness k_f of the bit law">
      <Real unit="N/m" min="0" max="1e12" start="2.5e7"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="bit_x0" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="formation undulation amplitude x0 of the bit law">
      <Real unit="m" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="bit_mu" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="torque coefficient mu_k of the bit law">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="bit_alpha1" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="alpha1 of the bit torque law">
      <Real unit="s/rad" min="0" max="1000" start="2"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="bit_alpha2" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="alpha2 of the bit torque law">
      <Real unit="s2/rad2" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="mud_density" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="drilling fluid density for buoyancy (0: none)">
      <Real unit="kg/m3" min="0" max="3000" start="0"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="bit_law" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="bit-rock law: formation (Khulief's formation spring with a drillability law), detournay (depth-of-cut law), prescribed (the paper's formula as a force, for comparison)">
      <String start="formation"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="autodriller" valueReference="301" causality="input" variability="discrete" description="true: the autodriller feeds the string to hold wob_setpoint from the surface WOB (hook load less its zero, taken while the bit is off bottom); off bottom it lowers the string at max_block_velocity until the bit tags; false: block_velocity is the feed. May change between steps (engage, release)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="max_block_velocity" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="the autodriller's largest block velocity">
      <Real unit="m/s" min="1e-6" max="1" start="0.02"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="formation_drillability" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="formation law: depth cut per revolution per newton of WOB (Bingham's drillability law, weight exponent 1)">
      <Real unit="m/N" min="0" max="1e-3" start="3.5e-8"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="rock_specific_energy" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="detournay: intrinsic specific energy of the rock epsilon">
      <Real unit="Pa" displayUnit="MPa" min="1" max="1e10" start="6e7"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="cutting_force_ratio" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="detournay: ratio zeta of the cutting force's axial to tangential component">
      <Real unit="1" min="0" max="10" start="0.6"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="contact_stress" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="detournay: contact stress sigma at the cutters' wearflats">
      <Real unit="Pa" displayUnit="MPa" min="0" max="1e10" start="6e7"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="wear_length" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="detournay: total wearflat length l">
      <Real unit="m" min="0" max="1" start="1.2e-3"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="wear_friction" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="detournay: friction coefficient mu at the wearflats">
      <Real unit="1" min="0" max="5" start="0.6"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="bit_geometry" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="detournay: bit geometry factor gamma">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="blades" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="detournay: number of blades n (the delay is one blade pass, 2 pi/n of rotation)">
      <Integer min="1" max="32" start="4"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="ssi_window" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="window of the stick-slip index">
      <Real unit="s" min="1e-3" max="3600" start="20"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="sensor_depth_1" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="measured depth (at the start) of the string material point observed by sensor 1">
      <Real unit="m" min="-1000" max="50000" start="2726.0"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="sensor_depth_2" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="measured depth (at the start) of the string material point observed by sensor 2">
      <Real unit="m" min="-1000" max="50000" start="4627.0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="sensor_depth_3" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="measured depth (at the start) of the string material point observed by sensor 3">
      <Real unit="m" min="-1000" max="50000" start="6017.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="sensor_depth_4" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="measured depth (at the start) of the string material point observed by sensor 4">
      <Real unit="m" min="-1000" max="50000" start="6175.0"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="config_file" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="path of a scenario JSON file (relative paths: the working directory, then the FMU resources); empty = the default scenario">
      <String start=""/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="profile_file" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="if set, a CSV written at fmi2Terminate: per contact point along the string, its md and the largest contact force, friction force and penetration over the run">
      <String start=""/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="memory_budget" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="size budget: a scenario whose estimated memory (elements, contact points, the band factorization, one saved state) is above it is refused at fmi2ExitInitializationMode before anything large is allocated">
      <Real unit="B" min="1e6" max="1e15" start="4e9"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="block_position" valueReference="58" causality="output" variability="continuous" initial="calculated" description="the travelling block's travel from its position at the start, positive down (negative: picked up); at most 30 m up">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="flow_rate" valueReference="4" causality="input" variability="continuous" description="mud flow pumped through the string (in the mud rig Hydraulics.bit_flow_rate); it turns a mud motor, if the string table's last section is one, and does nothing else">
      <Real unit="m3/s" displayUnit="L/min" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="motor_speed" valueReference="59" causality="output" variability="continuous" initial="calculated" description="the mud motor's rotor speed relative to its housing (the bit turns at the string's speed plus this); 0 without a motor">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="motor_differential_pressure" valueReference="60" causality="output" variability="continuous" initial="calculated" description="the pressure drop across the mud motor, from its flow and rotor speed (in the mud rig to Hydraulics.motor_differential_pressure); 0 without a motor">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="mud_motor_torque" valueReference="61" causality="output" variability="continuous" initial="calculated" description="the mud motor's torque on its rotor, from its differential pressure; 0 without a motor">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="autodriller_mode" valueReference="302" causality="input" variability="discrete" description="what the autodriller holds, as drillers and OSDC's Rig schema name the modes: 1 wob (wob_setpoint, from the surface WOB), 2 rop (rop_setpoint: the block fed at that rate), 3 torque (torque_setpoint, from the surface torque), 4 differential_pressure (differential_pressure_setpoint, from the mud motor's differential pressure; needs a motor). The steady start of modes 3 and 4 is at wob_setpoint. May change between steps, bumplessly">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="rop_setpoint" valueReference="5" causality="input" variability="continuous" description="the rate of penetration the autodriller feeds at in autodriller_mode 2 (rop), at most max_block_velocity">
      <Real unit="m/s" min="0" max="1" start="0.007"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="torque_setpoint" valueReference="6" causality="input" variability="continuous" description="the surface torque the autodriller holds in autodriller_mode 3 (torque)">
      <Real unit="N.m" displayUnit="kN.m" min="0" start="10000"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="differential_pressure_setpoint" valueReference="7" causality="input" variability="continuous" description="the mud motor's differential pressure the autodriller holds in autodriller_mode 4 (differential_pressure)">
      <Real unit="Pa" displayUnit="MPa" min="0" start="2000000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="77"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
