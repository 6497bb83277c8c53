<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AttitudeController" guid="{9b3e6f20-4c8d-4e1a-a7b5-2d6c0f8e3a42}" description="Guidance and attitude control of the micro-launcher: flight phases, command laws (27) and (29), optimal injection steering (31)-(35)" generationTool="microlauncher 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AttitudeController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logAll" description="All messages"/>
    <Category name="logPhases" description="Guidance phase changes and the cut-off"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="700" stepSize="0.02"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Mission time since lift-off" causality="local" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="attitude.start.roll" valueReference="100" description="Start-frame roll phi" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="attitude.start.yaw" valueReference="101" description="Start-frame yaw psi" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="attitude.start.pitch" valueReference="102" description="Start-frame pitch theta" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="attitude.geographic.roll" valueReference="103" description="Geographic roll phi_g" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="attitude.geographic.yaw" valueReference="104" description="Geographic yaw psi_g" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="attitude.geographic.pitch" valueReference="105" description="Geographic pitch theta_g" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="rates.p" valueReference="106" description="Body rate p" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="rates.q" valueReference="107" description="Body rate q" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="rates.r" valueReference="108" description="Body rate r" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="aero.alpha" valueReference="109" description="Incidence alpha" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="aero.beta" valueReference="110" description="Sideslip beta*" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="actuator.delta_l" valueReference="111" description="Roll RCS deflection delta_l" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="actuator.delta_m" valueReference="112" description="Yaw nozzle deflection delta_m" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="actuator.delta_n" valueReference="113" description="Pitch nozzle deflection delta_n" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="orbit.eccentricity" valueReference="114" description="Osculating eccentricity" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="orbit.inclination" valueReference="115" description="Osculating inclination" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="orbit.eccentric_anomaly" valueReference="116" description="Osculating eccentric anomaly" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="track_angle" valueReference="117" description="Track angle chi" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="thrust" valueReference="118" description="Main-engine thrust (zero: coast)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="axial_acceleration" valueReference="119" description="Thrust acceleration along the body axis (injection law 2)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="position_eci.x" valueReference="120" description="Inertial position, x (injection law 2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="position_eci.y" valueReference="121" description="Inertial position, y (injection law 2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="position_eci.z" valueReference="122" description="Inertial position, z: the Earth&apos;s axis (injection law 2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="velocity_eci.x" valueReference="123" description="Inertial velocity, x (injection law 2)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="velocity_eci.y" valueReference="124" description="Inertial velocity, y (injection law 2)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="velocity_eci.z" valueReference="125" description="Inertial velocity, z (injection law 2)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="stage" valueReference="150" description="Stage the vehicle is on" causality="input" variability="discrete">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="command.u_l" valueReference="200" description="Roll command u_l" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="command.u_m" valueReference="201" description="Yaw-channel command u_m" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="command.u_n" valueReference="202" description="Pitch-channel command u_n" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="guidance.desired.roll" valueReference="203" description="Desired roll of the active angle set" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="guidance.desired.yaw" valueReference="204" description="Desired yaw of the active angle set" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="guidance.desired.pitch" valueReference="205" description="Desired pitch of the active angle set (Fig. 5 &apos;Ted&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="control.pitch_rate_feed_forward" valueReference="450" description="Feed the desired pitch rate of the pitch-over forward into the rate signals u_q, u_r (false: exactly relation (26))" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="guidance.injection_law" valueReference="451" description="Injection law: 1 the paper&apos;s timed raise Delta3 and circularisation (32), 2 closed loop on the target orbit (guidance.target_altitude; reads axial_acceleration, position_eci, velocity_eci)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="engine.cutoff" valueReference="220" description="Main-engine cut-off command (end of mission)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="guidance.phase" valueReference="221" description="Guidance phase: 1 vertical, 2 pitch-over, 3 constant pitch, 4 gravity turn, 5 coast, 6 semi-major-axis raise, 7 circularisation, 8 end of mission" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="guidance.angle_set" valueReference="222" description="Angle set of the command law: 1 start frame (27), 2 geographic (29)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="guidance.t1" valueReference="300" description="End of the vertical flight t1" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="10000" start="2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="guidance.t2" valueReference="301" description="End of the pitch-over t2" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="10000" start="7"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="guidance.theta0" valueReference="302" description="Start-frame pitch at lift-off theta_0" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="1.5707963267948966" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="guidance.theta1" valueReference="303" description="Pitch at the end of the pitch-over theta_1" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="1.5707963267948966" start="1.0122909661567112"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="guidance.delta1" valueReference="304" description="Constant-pitch duration Delta1" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="10000" start="10"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="guidance.delta2" valueReference="305" description="Coast from the end of the stage-2 burn to the injection Delta2 (must match the vehicle&apos;s stage-3 ignition)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="10000" start="91.7"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="guidance.delta3" valueReference="306" description="Semi-major-axis raise duration Delta3" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="10000" start="172.9"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="guidance.yaw_ascent" valueReference="307" description="Desired start-frame yaw in the ascent psi_d" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="guidance.roll" valueReference="308" description="Desired roll phi_d" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.15" max="3.15" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="guidance.k3" valueReference="309" description="Inclination feedback gain k3, relation (35)" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="20"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="guidance.target_inclination" valueReference="310" description="Target inclination i_d, relation (35)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="3.141592653589793" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="guidance.cutoff_eccentricity" valueReference="311" description="Cut-off when the eccentricity falls below this" causality="parameter" variability="fixed">
      <Real min="1e-9" max="0.5" start="0.0003"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="guidance.coast_thrust_threshold" valueReference="312" description="Thrust below which the vehicle coasts (roll control only)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="guidance.blend_time" valueReference="313" description="Fade time of the bumpless-transfer offsets" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="guidance.pitch_over_incidence_gain_scale" valueReference="314" description="Factor on the incidence and sideslip gains k_alpha, k_beta during the pitch-over" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0.6"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="guidance.target_altitude" valueReference="315" description="Injection law 2: altitude of the target circular orbit above the equatorial radius" causality="parameter" variability="fixed">
      <Real unit="m" min="150000" max="2000000" start="496000"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="guidance.terminal_time_to_go" valueReference="316" description="Injection law 2: time to go below which the thrust elevation is held (phase 7)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="1000" start="3"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="guidance.terminal_eccentricity" valueReference="317" description="Injection law 1: eccentricity below which the desired pitch of (32) is held (must exceed guidance.cutoff_eccentricity)" causality="parameter" variability="fixed">
      <Real min="1e-9" max="0.5" start="0.01"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="guidance.injection_sideslip_gain_scale" valueReference="318" description="Factor on the sideslip gain k_beta of (29) in phases 6-7 (in vacuum beta* is the angle to the Earth-relative velocity; with injection law 2 also on k_alpha); 1 is the paper&apos;s" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="control.ascent.k_roll" valueReference="400" description="Relation (26) roll-angle gain k_u^phi, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="8"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="control.ascent.k_pitch" valueReference="401" description="Relation (26) pitch-angle gain k_u^theta, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="3"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="control.ascent.k_yaw" valueReference="402" description="Relation (26) yaw-angle gain k_u^psi, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="3"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="control.ascent.k_p" valueReference="403" description="Relation (26) roll-rate gain k_u^p [s], ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="4"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="control.ascent.k_q" valueReference="404" description="Relation (26) yaw-rate gain k_u^q [s], ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.6"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="control.ascent.k_r" valueReference="405" description="Relation (26) pitch-rate gain k_u^r [s], ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.6"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="control.ascent.k_alpha" valueReference="406" description="Relation (26) incidence gain k_u^alpha, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.35"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="control.ascent.k_beta" valueReference="407" description="Relation (26) sideslip gain k_u^beta, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.35"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="control.ascent.k_delta_n" valueReference="408" description="Relation (26) pitch-deflection feedback k_u^delta_n, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="control.ascent.k_delta_m" valueReference="409" description="Relation (26) yaw-deflection feedback k_u^delta_m, ascent law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="control.injection.k_roll" valueReference="420" description="Relation (26) roll-angle gain k_u^phi, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="8"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="control.injection.k_pitch" valueReference="421" description="Relation (26) pitch-angle gain k_u^theta, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="1.4"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="control.injection.k_yaw" valueReference="422" description="Relation (26) yaw-angle gain k_u^psi, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="1.4"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="control.injection.k_p" valueReference="423" description="Relation (26) roll-rate gain k_u^p [s], injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="4"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="control.injection.k_q" valueReference="424" description="Relation (26) yaw-rate gain k_u^q [s], injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="1.05"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="control.injection.k_r" valueReference="425" description="Relation (26) pitch-rate gain k_u^r [s], injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="1.05"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="control.injection.k_alpha" valueReference="426" description="Relation (26) incidence gain k_u^alpha, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.35"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="control.injection.k_beta" valueReference="427" description="Relation (26) sideslip gain k_u^beta, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0.35"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="control.injection.k_delta_n" valueReference="428" description="Relation (26) pitch-deflection feedback k_u^delta_n, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="control.injection.k_delta_m" valueReference="429" description="Relation (26) yaw-deflection feedback k_u^delta_m, injection law" causality="parameter" variability="fixed">
      <Real min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="control.stage_gain_scale[1]" valueReference="440" description="Factor on the nozzle-channel gains while on stage 1 (gain schedule)" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="control.stage_gain_scale[2]" valueReference="441" description="Factor on the nozzle-channel gains while on stage 2 (gain schedule)" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0.15"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="control.stage_gain_scale[3]" valueReference="442" description="Factor on the nozzle-channel gains while on stage 3 and any later stage of a vehicle with more (gain schedule)" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 35 36 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
