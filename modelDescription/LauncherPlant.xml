<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LauncherPlant" guid="{5f1d3c8e-7a2b-4c61-9e0d-1b7f4a2c9d11}" description="6DOF three-stage micro-launcher plant (translational dynamics in the quasi-velocity frame over a rotating J2 Earth, body-frame rotation, start-frame and geographic Euler angles, aerodynamic angles, polynomial aerodynamics, TVC and roll RCS with first-order actuators)" generationTool="microlauncher 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="LauncherPlant" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="LauncherPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3/s2">
      <BaseUnit m="3" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logAll" description="All messages"/>
    <Category name="logEvents" description="Stage events, cut-off and flight failures"/>
    <Category name="logStep" description="Every communication step (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="700" stepSize="0.02"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Mission time since lift-off" causality="local" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="altitude" valueReference="100" description="Height above the WGS-84 ellipsoid (geometric; the atmosphere&apos;s altitude)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="speed" valueReference="101" description="Earth-relative speed V" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="mach" valueReference="102" description="Mach number" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="dynamic_pressure" valueReference="103" description="Dynamic pressure" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="mass" valueReference="104" description="Vehicle mass" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="climb_angle" valueReference="105" description="Climb angle gamma (Fig. 5 &apos;ga&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="attitude.start.roll" valueReference="106" description="Start-frame roll phi, relation (13) (Fig. 7 &apos;fi&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="attitude.start.yaw" valueReference="107" description="Start-frame yaw psi, relation (13) (Fig. 6 &apos;ps&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="attitude.start.pitch" valueReference="108" description="Start-frame pitch theta, relation (13) (Fig. 5 &apos;Te&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="attitude.geographic.roll" valueReference="109" description="Geographic roll phi_g, relation (19)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="attitude.geographic.yaw" valueReference="110" description="Geographic yaw (heading) psi_g, positive towards west, relation (19)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="attitude.geographic.pitch" valueReference="111" description="Geographic pitch theta_g above the horizon, relation (19)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="rates.p" valueReference="112" description="Roll rate p (inertial, body axes) (Fig. 7 &apos;p&apos;)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rates.q" valueReference="113" description="Body rate q about y relative to inertial space (yaw channel)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rates.r" valueReference="114" description="Body rate r about z relative to inertial space (pitch channel)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="aero.alpha" valueReference="115" description="Incidence alpha, relation (24) (Fig. 5 &apos;alfa&apos;), in (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="aero.beta" valueReference="116" description="Sideslip beta*, relation (24) (Fig. 6 &apos;beta&apos;), in (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="actuator.delta_l" valueReference="117" description="Equivalent roll RCS deflection delta_l (Fig. 7 &apos;dl&apos;)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="actuator.delta_m" valueReference="118" description="Yaw-channel thrust deflection delta_m (Fig. 6 &apos;dm&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="actuator.delta_n" valueReference="119" description="Pitch-channel thrust deflection delta_n (Fig. 5 &apos;dn&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="orbit.eccentricity" valueReference="120" description="Osculating eccentricity" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="orbit.inclination" valueReference="121" description="Osculating inclination" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="orbit.eccentric_anomaly" valueReference="122" description="Osculating eccentric anomaly (psi of relations 31-32)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="track_angle" valueReference="123" description="Track angle chi, positive from north towards west (Fig. 6 &apos;hi&apos;)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="thrust" valueReference="124" description="Main-engine thrust after the ambient-pressure correction" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="aero.bank" valueReference="125" description="Aerodynamic bank angle mu, relation (24), in (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="orbit.semi_major_axis" valueReference="126" description="Osculating semi-major axis" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="orbit.perigee_altitude" valueReference="127" description="Osculating perigee altitude above the equatorial radius" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="orbit.apogee_altitude" valueReference="128" description="Osculating apogee altitude above the equatorial radius (1e30 for an open orbit)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="latitude" valueReference="129" description="Geocentric latitude" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="longitude" valueReference="130" description="Earth-fixed longitude" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="propellant_remaining" valueReference="131" description="Propellant left in the stage the vehicle is on" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="axial_acceleration" valueReference="132" description="Non-gravitational acceleration along the body axis" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="position_eci.x" valueReference="133" description="Inertial position, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="position_eci.y" valueReference="134" description="Inertial position, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="position_eci.z" valueReference="135" description="Inertial position, z (Earth&apos;s axis)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="velocity_eci.x" valueReference="136" description="Inertial velocity, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="velocity_eci.y" valueReference="137" description="Inertial velocity, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="velocity_eci.z" valueReference="138" description="Inertial velocity, z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="geodetic_latitude" valueReference="140" description="Geodetic latitude (of the ellipsoid&apos;s normal; &apos;latitude&apos; is the geocentric one)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="velocity_ned.north" valueReference="141" description="Earth-relative velocity, local geodetic north component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="velocity_ned.east" valueReference="142" description="Earth-relative velocity, east component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="velocity_ned.down" valueReference="143" description="Earth-relative velocity, down component (negative: climbing)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="attitude_ned.yaw" valueReference="144" description="Yaw (heading) of the body relative to local geodetic NED, 3-2-1, from north towards east, in (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="attitude_ned.pitch" valueReference="145" description="Pitch of the body x axis above the local horizontal, 3-2-1 relative to NED, in [-pi/2, pi/2]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="attitude_ned.roll" valueReference="146" description="Roll of the body relative to local NED, 3-2-1, in (-pi, pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="air_density" valueReference="147" description="Air density (US-76 at the height above the ellipsoid)" causality="output" variability="continuous">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="speed_of_sound" valueReference="148" description="Speed of sound (US-76 at the height above the ellipsoid)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="gravity" valueReference="149" description="Magnitude of the gravitation at the vehicle (the integration.gravity_model&apos;s; no centrifugal term)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="aero.force_body.x" valueReference="150" description="Aerodynamic force alone, body x (towards the nose)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="aero.force_body.y" valueReference="151" description="Aerodynamic force alone, body y" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="aero.force_body.z" valueReference="152" description="Aerodynamic force alone, body z" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="stage" valueReference="190" description="Stage the vehicle is on (1, 2, ... up to the vehicle&apos;s stage count)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="engine.is_cut_off" valueReference="191" description="The main engine has been cut off" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="command.u_l" valueReference="200" description="Roll command u_l, relation (27)/(29)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="command.u_m" valueReference="201" description="Yaw-channel command u_m (drives delta_m)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="command.u_n" valueReference="202" description="Pitch-channel command u_n (drives delta_n)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="engine.cutoff" valueReference="203" description="Cut the main engine off (irreversible) at the start of the next step" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="initial.latitude" valueReference="300" description="Geocentric latitude of the pad" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.55" max="1.55" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="initial.longitude" valueReference="301" description="Longitude of the pad" causality="parameter" variability="fixed">
      <Real unit="rad" min="-7" max="7" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="initial.azimuth" valueReference="302" description="Launch azimuth from north towards east (start-frame x axis)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-7" max="7" start="0.13962634015954636"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="initial.altitude" valueReference="303" description="Altitude at lift-off" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="100000" start="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="initial.speed" valueReference="304" description="Earth-relative speed along the axis at lift-off (must be &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="1e-6" max="10000" start="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="initial.pitch" valueReference="305" description="Start-frame pitch at lift-off (pi/2: vertical)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="integration.max_step" valueReference="306" description="Largest internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.00001" max="1" start="0.02"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="integration.track_regularisation_speed" valueReference="307" description="Horizontal-speed scale of the track-angle regularisation at the vertical" causality="parameter" variability="fixed">
      <Real unit="m/s" min="1e-9" max="10" start="0.01"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="integration.geographic_sync_pitch" valueReference="308" description="Geographic angles slaved to the attitude matrix above this |pitch|" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.5" max="1.5707963267948966" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vehicle.aero.reference_area" valueReference="309" description="Aerodynamic reference area S_ref" causality="parameter" variability="fixed">
      <Real unit="m2" min="1e-6" max="1000" start="0.5027"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="vehicle.aero.reference_length" valueReference="310" description="Aerodynamic reference length L_ref" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-6" max="1000" start="0.8"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="vehicle.aero.moment_reference_x" valueReference="311" description="Moment reference point, distance from the nose" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="actuator.tau_roll" valueReference="312" description="Roll RCS time constant tau_dl, relation (36)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="actuator.tau_yaw" valueReference="313" description="Yaw TVC time constant tau_dm, relation (36)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="actuator.tau_pitch" valueReference="314" description="Pitch TVC time constant tau_dn, relation (36)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="actuator.roll_limit" valueReference="315" description="Limit of the equivalent roll deflection delta_l" causality="parameter" variability="fixed">
      <Real min="1e-9" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="actuator.yaw_limit" valueReference="316" description="Limit of the yaw nozzle deflection delta_m" causality="parameter" variability="fixed">
      <Real unit="rad" min="1e-9" max="1.5" start="0.10472"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="actuator.pitch_limit" valueReference="317" description="Limit of the pitch nozzle deflection delta_n" causality="parameter" variability="fixed">
      <Real unit="rad" min="1e-9" max="1.5" start="0.10472"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="rcs.thrust" valueReference="318" description="Roll RCS thrust T_r, relation (12)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="1000000" start="20"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="rcs.arm" valueReference="319" description="Roll RCS arm d, relation (12)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="100" start="0.4"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="integration.start_resync_yaw" valueReference="320" description="Start-frame angles re-initialised from the geographic ones above this |yaw|" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.5" max="1.5707963267948966" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="integration.aero_resync_sideslip" valueReference="321" description="Aerodynamic angles re-initialised from the attitude above this |sideslip|" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.5" max="1.5707963267948966" start="1.3962634015954636"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="failure.tumbling_incidence" valueReference="322" description="Flight failure (Discard): |incidence| or |sideslip| above this under dynamic pressure" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="3.141592653589793" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="failure.tumbling_min_dynamic_pressure" valueReference="323" description="Dynamic pressure above which a large incidence is a loss of control" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0" max="10000000" start="1000"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="failure.reentry_altitude" valueReference="324" description="Flight failure (Discard): altitude below this after the cut-off (0: no check)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="1000000" start="100000"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="earth.gm" valueReference="325" description="Gravitational parameter GM of the Earth (default WGS-84&apos;s 3.986004418e14)" causality="parameter" variability="fixed">
      <Real unit="m3/s2" min="100000" max="1e20" start="398600441800000"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="earth.j2" valueReference="326" description="Second zonal harmonic J2 of the gravitation, on earth.equatorial_radius (default 1.08263e-3)" causality="parameter" variability="fixed">
      <Real min="0" max="0.01" start="0.00108263"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="earth.equatorial_radius" valueReference="327" description="Equatorial radius a: the ellipsoid&apos;s semi-major axis, J2&apos;s and the orbit altitudes&apos; reference radius" causality="parameter" variability="fixed">
      <Real unit="m" min="1000000" max="100000000" start="6378137"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="earth.flattening" valueReference="328" description="Flattening f = (a - b)/a of the ellipsoid (default WGS-84&apos;s 1/298.257223563; 0: a sphere)" causality="parameter" variability="fixed">
      <Real min="0" max="0.1" start="0.0033528106647474805"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="earth.rotation_rate" valueReference="329" description="Rotation rate of the Earth relative to inertial space (default 7.292115e-5; 0: not rotating)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" max="0.001" start="0.00007292115"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="initial.general.geodetic_latitude" valueReference="330" description="General start (initial.mode = 2): geodetic latitude of the vehicle" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5533430342749535" max="1.5533430342749535" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="initial.general.longitude" valueReference="331" description="General start: longitude, positive east" causality="parameter" variability="fixed">
      <Real unit="rad" min="-7" max="7" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="initial.general.altitude" valueReference="332" description="General start: height above the ellipsoid (geometric)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="10000000" start="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="initial.general.velocity_ned.north" valueReference="333" description="General start: Earth-relative velocity, local geodetic north component (0 with east and down: at rest)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="initial.general.velocity_ned.east" valueReference="334" description="General start: Earth-relative velocity, east component" causality="parameter" variability="fixed">
      <Real unit="m/s" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="initial.general.velocity_ned.down" valueReference="335" description="General start: Earth-relative velocity, down component (negative: climbing)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="initial.general.attitude_ned.yaw" valueReference="336" description="General start: yaw (heading) of the body x axis from north towards east, 3-2-1 relative to local NED" causality="parameter" variability="fixed">
      <Real unit="rad" min="-7" max="7" start="0.13962634015954636"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="initial.general.attitude_ned.pitch" valueReference="337" description="General start: pitch of the body x axis above the local horizontal, 3-2-1 relative to local NED (pi/2: nose up)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="initial.general.attitude_ned.roll" valueReference="338" description="General start: roll about the body x axis, 3-2-1 relative to local NED" causality="parameter" variability="fixed">
      <Real unit="rad" min="-7" max="7" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="initial.general.body_rate_wrt_earth.p" valueReference="339" description="General start: body rate relative to the Earth about body x (0 with q and r: no rotation relative to the ground)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="initial.general.body_rate_wrt_earth.q" valueReference="340" description="General start: body rate relative to the Earth about body y" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="initial.general.body_rate_wrt_earth.r" valueReference="341" description="General start: body rate relative to the Earth about body z" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="vehicle.mass_table.rows" valueReference="400" description="Rows of the mass table in use" causality="parameter" variability="fixed">
      <Integer min="1" max="16" start="11"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table.rows" valueReference="401" description="Rows of the stage-1 vacuum thrust table in use" causality="parameter" variability="fixed">
      <Integer min="0" max="8" start="5"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table.rows" valueReference="402" description="Rows of the stage-2 vacuum thrust table in use" causality="parameter" variability="fixed">
      <Integer min="0" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table.rows" valueReference="403" description="Rows of the stage-3 vacuum thrust table in use" causality="parameter" variability="fixed">
      <Integer min="0" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vehicle.aero.mach_rows" valueReference="404" description="Mach breakpoints of the aerodynamic tables in use" causality="parameter" variability="fixed">
      <Integer min="1" max="12" start="9"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="integration.gravity_model" valueReference="405" description="Gravitation: 0 none, 1 point mass, 2 point mass + J2 (the paper&apos;s)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="initial.mode" valueReference="406" description="Initial state: 1 the paper&apos;s lift-off (initial.latitude ... initial.pitch, the reference mission), 2 the general state initial.general.* (geodetic position, NED velocity including zero, attitude relative to NED, body rates relative to the Earth)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="vehicle.file" valueReference="450" description="Vehicle JSON file (relative paths are looked up in the FMU&apos;s resources/ first); applied when set, cells set afterwards override it; empty: the built-in reference vehicle (resources/reference_vehicle.json)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="vehicle.mass_table[1].time" valueReference="1000" description="Mass table row 1: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="vehicle.mass_table[1].mass" valueReference="1001" description="Mass table row 1: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="6158.491170752008"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="vehicle.mass_table[1].x_cg" valueReference="1002" description="Mass table row 1: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="7.5157097566310815"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="vehicle.mass_table[1].roll_inertia" valueReference="1003" description="Mass table row 1: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="523.7638342085604"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="vehicle.mass_table[1].transverse_inertia" valueReference="1004" description="Mass table row 1: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="43010.392165433004"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vehicle.mass_table[2].time" valueReference="1005" description="Mass table row 2: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="10"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="vehicle.mass_table[2].mass" valueReference="1006" description="Mass table row 2: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="5328.998382231417"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="vehicle.mass_table[2].x_cg" valueReference="1007" description="Mass table row 2: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="7.013378245791557"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="vehicle.mass_table[2].roll_inertia" valueReference="1008" description="Mass table row 2: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="459.7743905226863"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vehicle.mass_table[2].transverse_inertia" valueReference="1009" description="Mass table row 2: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="37209.15020542422"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vehicle.mass_table[3].time" valueReference="1010" description="Mass table row 3: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="75"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="vehicle.mass_table[3].mass" valueReference="1011" description="Mass table row 3: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="1958.4911707520073"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vehicle.mass_table[3].x_cg" valueReference="1012" description="Mass table row 3: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="4.972236956477101"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="vehicle.mass_table[3].roll_inertia" valueReference="1013" description="Mass table row 3: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="199.76383420856044"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vehicle.mass_table[3].transverse_inertia" valueReference="1014" description="Mass table row 3: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="13636.759785225693"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vehicle.mass_table[4].time" valueReference="1015" description="Mass table row 4: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="75"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vehicle.mass_table[4].mass" valueReference="1016" description="Mass table row 4: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="1458.4911707520073"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vehicle.mass_table[4].x_cg" valueReference="1017" description="Mass table row 4: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="3.599461061831738"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="vehicle.mass_table[4].roll_inertia" valueReference="1018" description="Mass table row 4: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="119.76383420856045"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="vehicle.mass_table[4].transverse_inertia" valueReference="1019" description="Mass table row 4: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="1122.5953432812196"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="vehicle.mass_table[5].time" valueReference="1020" description="Mass table row 5: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="76"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="vehicle.mass_table[5].mass" valueReference="1021" description="Mass table row 5: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="1458.4911707520073"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vehicle.mass_table[5].x_cg" valueReference="1022" description="Mass table row 5: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="3.599461061831738"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="vehicle.mass_table[5].roll_inertia" valueReference="1023" description="Mass table row 5: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="119.76383420856045"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="vehicle.mass_table[5].transverse_inertia" valueReference="1024" description="Mass table row 5: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="1122.5953432812196"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="vehicle.mass_table[6].time" valueReference="1025" description="Mass table row 6: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="129"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="vehicle.mass_table[6].mass" valueReference="1026" description="Mass table row 6: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="495"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="vehicle.mass_table[6].x_cg" valueReference="1027" description="Mass table row 6: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.861"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="vehicle.mass_table[6].roll_inertia" valueReference="1028" description="Mass table row 6: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="46"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="vehicle.mass_table[6].transverse_inertia" valueReference="1029" description="Mass table row 6: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="632"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="vehicle.mass_table[7].time" valueReference="1030" description="Mass table row 7: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="129"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="vehicle.mass_table[7].mass" valueReference="1031" description="Mass table row 7: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="470"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="vehicle.mass_table[7].x_cg" valueReference="1032" description="Mass table row 7: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.96"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="vehicle.mass_table[7].roll_inertia" valueReference="1033" description="Mass table row 7: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="43"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="vehicle.mass_table[7].transverse_inertia" valueReference="1034" description="Mass table row 7: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="531"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="vehicle.mass_table[8].time" valueReference="1035" description="Mass table row 8: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="130"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="vehicle.mass_table[8].mass" valueReference="1036" description="Mass table row 8: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="470"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="vehicle.mass_table[8].x_cg" valueReference="1037" description="Mass table row 8: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.96"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="vehicle.mass_table[8].roll_inertia" valueReference="1038" description="Mass table row 8: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="43"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="vehicle.mass_table[8].transverse_inertia" valueReference="1039" description="Mass table row 8: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="531"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="vehicle.mass_table[9].time" valueReference="1040" description="Mass table row 9: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="130"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="vehicle.mass_table[9].mass" valueReference="1041" description="Mass table row 9: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="350"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="vehicle.mass_table[9].x_cg" valueReference="1042" description="Mass table row 9: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.45"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="vehicle.mass_table[9].roll_inertia" valueReference="1043" description="Mass table row 9: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="24"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="vehicle.mass_table[9].transverse_inertia" valueReference="1044" description="Mass table row 9: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="95"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="vehicle.mass_table[10].time" valueReference="1045" description="Mass table row 10: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="220.7"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="vehicle.mass_table[10].mass" valueReference="1046" description="Mass table row 10: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="350"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="vehicle.mass_table[10].x_cg" valueReference="1047" description="Mass table row 10: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.45"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="vehicle.mass_table[10].roll_inertia" valueReference="1048" description="Mass table row 10: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="24"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="vehicle.mass_table[10].transverse_inertia" valueReference="1049" description="Mass table row 10: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="95"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="vehicle.mass_table[11].time" valueReference="1050" description="Mass table row 11: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="669.1090712499999"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="vehicle.mass_table[11].mass" valueReference="1051" description="Mass table row 11: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="114"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="vehicle.mass_table[11].x_cg" valueReference="1052" description="Mass table row 11: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="2.11"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="vehicle.mass_table[11].roll_inertia" valueReference="1053" description="Mass table row 11: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="9"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="vehicle.mass_table[11].transverse_inertia" valueReference="1054" description="Mass table row 11: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="59"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="vehicle.mass_table[12].time" valueReference="1055" description="Mass table row 12: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="vehicle.mass_table[12].mass" valueReference="1056" description="Mass table row 12: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="vehicle.mass_table[12].x_cg" valueReference="1057" description="Mass table row 12: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="vehicle.mass_table[12].roll_inertia" valueReference="1058" description="Mass table row 12: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="vehicle.mass_table[12].transverse_inertia" valueReference="1059" description="Mass table row 12: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="vehicle.mass_table[13].time" valueReference="1060" description="Mass table row 13: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="vehicle.mass_table[13].mass" valueReference="1061" description="Mass table row 13: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="vehicle.mass_table[13].x_cg" valueReference="1062" description="Mass table row 13: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="vehicle.mass_table[13].roll_inertia" valueReference="1063" description="Mass table row 13: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="vehicle.mass_table[13].transverse_inertia" valueReference="1064" description="Mass table row 13: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="vehicle.mass_table[14].time" valueReference="1065" description="Mass table row 14: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="vehicle.mass_table[14].mass" valueReference="1066" description="Mass table row 14: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="vehicle.mass_table[14].x_cg" valueReference="1067" description="Mass table row 14: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="vehicle.mass_table[14].roll_inertia" valueReference="1068" description="Mass table row 14: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="vehicle.mass_table[14].transverse_inertia" valueReference="1069" description="Mass table row 14: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="vehicle.mass_table[15].time" valueReference="1070" description="Mass table row 15: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="vehicle.mass_table[15].mass" valueReference="1071" description="Mass table row 15: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="vehicle.mass_table[15].x_cg" valueReference="1072" description="Mass table row 15: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="vehicle.mass_table[15].roll_inertia" valueReference="1073" description="Mass table row 15: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="vehicle.mass_table[15].transverse_inertia" valueReference="1074" description="Mass table row 15: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="vehicle.mass_table[16].time" valueReference="1075" description="Mass table row 16: time since lift-off (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="vehicle.mass_table[16].mass" valueReference="1076" description="Mass table row 16: mass (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="vehicle.mass_table[16].x_cg" valueReference="1077" description="Mass table row 16: centre of mass, distance from the nose (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="vehicle.mass_table[16].roll_inertia" valueReference="1078" description="Mass table row 16: roll moment of inertia A (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="vehicle.mass_table[16].transverse_inertia" valueReference="1079" description="Mass table row 16: transverse moment of inertia B = C (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[1].time" valueReference="2000" description="Stage 1 thrust table row 1: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[1].thrust_vac" valueReference="2001" description="Stage 1 thrust table row 1: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="223700"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[2].time" valueReference="2002" description="Stage 1 thrust table row 2: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="10"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[2].thrust_vac" valueReference="2003" description="Stage 1 thrust table row 2: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="223700"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[3].time" valueReference="2004" description="Stage 1 thrust table row 3: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="10"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[3].thrust_vac" valueReference="2005" description="Stage 1 thrust table row 3: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="139800"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[4].time" valueReference="2006" description="Stage 1 thrust table row 4: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="75"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[4].thrust_vac" valueReference="2007" description="Stage 1 thrust table row 4: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="139800"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[5].time" valueReference="2008" description="Stage 1 thrust table row 5: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="75"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[5].thrust_vac" valueReference="2009" description="Stage 1 thrust table row 5: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[6].time" valueReference="2010" description="Stage 1 thrust table row 6: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[6].thrust_vac" valueReference="2011" description="Stage 1 thrust table row 6: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[7].time" valueReference="2012" description="Stage 1 thrust table row 7: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[7].thrust_vac" valueReference="2013" description="Stage 1 thrust table row 7: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[8].time" valueReference="2014" description="Stage 1 thrust table row 8: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="vehicle.stage[1].thrust_table[8].thrust_vac" valueReference="2015" description="Stage 1 thrust table row 8: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="vehicle.stage[1].nozzle_exit_area" valueReference="2090" description="Stage 1: nozzle exit area A_e (thrust loss p_a A_e)" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="vehicle.stage[1].nozzle_exit_x" valueReference="2091" description="Stage 1: nozzle exit, distance from the nose (thrust arm)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000" max="1000" start="12.1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="vehicle.stage[1].propellant" valueReference="2092" description="Stage 1: loaded propellant" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="10000000" start="4200"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="vehicle.stage[1].isp" valueReference="2093" description="Stage 1: vacuum specific impulse" causality="parameter" variability="fixed">
      <Real unit="s" min="1" max="10000" start="275"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[1].time" valueReference="2100" description="Stage 2 thrust table row 1: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="76"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[1].thrust_vac" valueReference="2101" description="Stage 2 thrust table row 1: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="51700"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[2].time" valueReference="2102" description="Stage 2 thrust table row 2: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="129"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[2].thrust_vac" valueReference="2103" description="Stage 2 thrust table row 2: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="51700"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[3].time" valueReference="2104" description="Stage 2 thrust table row 3: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="129"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[3].thrust_vac" valueReference="2105" description="Stage 2 thrust table row 3: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[4].time" valueReference="2106" description="Stage 2 thrust table row 4: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[4].thrust_vac" valueReference="2107" description="Stage 2 thrust table row 4: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[5].time" valueReference="2108" description="Stage 2 thrust table row 5: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[5].thrust_vac" valueReference="2109" description="Stage 2 thrust table row 5: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[6].time" valueReference="2110" description="Stage 2 thrust table row 6: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[6].thrust_vac" valueReference="2111" description="Stage 2 thrust table row 6: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[7].time" valueReference="2112" description="Stage 2 thrust table row 7: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[7].thrust_vac" valueReference="2113" description="Stage 2 thrust table row 7: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[8].time" valueReference="2114" description="Stage 2 thrust table row 8: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="vehicle.stage[2].thrust_table[8].thrust_vac" valueReference="2115" description="Stage 2 thrust table row 8: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="vehicle.stage[2].nozzle_exit_area" valueReference="2190" description="Stage 2: nozzle exit area A_e (thrust loss p_a A_e)" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="100" start="0.12"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="vehicle.stage[2].nozzle_exit_x" valueReference="2191" description="Stage 2: nozzle exit, distance from the nose (thrust arm)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000" max="1000" start="6.5"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="vehicle.stage[2].propellant" valueReference="2192" description="Stage 2: loaded propellant" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="10000000" start="965"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="vehicle.stage[2].isp" valueReference="2193" description="Stage 2: vacuum specific impulse" causality="parameter" variability="fixed">
      <Real unit="s" min="1" max="10000" start="290"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[1].time" valueReference="2200" description="Stage 3 thrust table row 1: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="220.7"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[1].thrust_vac" valueReference="2201" description="Stage 3 thrust table row 1: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="1600"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[2].time" valueReference="2202" description="Stage 3 thrust table row 2: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="669.1090712499999"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[2].thrust_vac" valueReference="2203" description="Stage 3 thrust table row 2: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="1600"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[3].time" valueReference="2204" description="Stage 3 thrust table row 3: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="669.1090712499999"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[3].thrust_vac" valueReference="2205" description="Stage 3 thrust table row 3: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[4].time" valueReference="2206" description="Stage 3 thrust table row 4: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[4].thrust_vac" valueReference="2207" description="Stage 3 thrust table row 4: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[5].time" valueReference="2208" description="Stage 3 thrust table row 5: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[5].thrust_vac" valueReference="2209" description="Stage 3 thrust table row 5: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[6].time" valueReference="2210" description="Stage 3 thrust table row 6: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[6].thrust_vac" valueReference="2211" description="Stage 3 thrust table row 6: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[7].time" valueReference="2212" description="Stage 3 thrust table row 7: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[7].thrust_vac" valueReference="2213" description="Stage 3 thrust table row 7: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[8].time" valueReference="2214" description="Stage 3 thrust table row 8: time since lift-off" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="vehicle.stage[3].thrust_table[8].thrust_vac" valueReference="2215" description="Stage 3 thrust table row 8: vacuum thrust (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="vehicle.stage[3].nozzle_exit_area" valueReference="2290" description="Stage 3: nozzle exit area A_e (thrust loss p_a A_e)" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="100" start="0.02"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="vehicle.stage[3].nozzle_exit_x" valueReference="2291" description="Stage 3: nozzle exit, distance from the nose (thrust arm)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000" max="1000" start="3.2"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="vehicle.stage[3].propellant" valueReference="2292" description="Stage 3: loaded propellant" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="10000000" start="240"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="vehicle.stage[3].isp" valueReference="2293" description="Stage 3: vacuum specific impulse" causality="parameter" variability="fixed">
      <Real unit="s" min="1" max="10000" start="310"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="vehicle.aero.mach[1]" valueReference="3000" description="Aerodynamic tables: Mach breakpoint 1" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="vehicle.aero.mach[2]" valueReference="3001" description="Aerodynamic tables: Mach breakpoint 2" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0.8"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="vehicle.aero.mach[3]" valueReference="3002" description="Aerodynamic tables: Mach breakpoint 3" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="vehicle.aero.mach[4]" valueReference="3003" description="Aerodynamic tables: Mach breakpoint 4" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="1.2"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="vehicle.aero.mach[5]" valueReference="3004" description="Aerodynamic tables: Mach breakpoint 5" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="1.5"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="vehicle.aero.mach[6]" valueReference="3005" description="Aerodynamic tables: Mach breakpoint 6" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="vehicle.aero.mach[7]" valueReference="3006" description="Aerodynamic tables: Mach breakpoint 7" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="3"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="vehicle.aero.mach[8]" valueReference="3007" description="Aerodynamic tables: Mach breakpoint 8" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="5"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="vehicle.aero.mach[9]" valueReference="3008" description="Aerodynamic tables: Mach breakpoint 9" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="10"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="vehicle.aero.mach[10]" valueReference="3009" description="Aerodynamic tables: Mach breakpoint 10" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="vehicle.aero.mach[11]" valueReference="3010" description="Aerodynamic tables: Mach breakpoint 11" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="vehicle.aero.mach[12]" valueReference="3011" description="Aerodynamic tables: Mach breakpoint 12" causality="parameter" variability="fixed">
      <Real min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="vehicle.aero.a1[1]" valueReference="3100" description="Relation (10) coefficient a1 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.3"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="vehicle.aero.a1[2]" valueReference="3101" description="Relation (10) coefficient a1 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.3"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="vehicle.aero.a1[3]" valueReference="3102" description="Relation (10) coefficient a1 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.5"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="vehicle.aero.a1[4]" valueReference="3103" description="Relation (10) coefficient a1 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.55"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="vehicle.aero.a1[5]" valueReference="3104" description="Relation (10) coefficient a1 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.48"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="vehicle.aero.a1[6]" valueReference="3105" description="Relation (10) coefficient a1 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.4"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="vehicle.aero.a1[7]" valueReference="3106" description="Relation (10) coefficient a1 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.32"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="vehicle.aero.a1[8]" valueReference="3107" description="Relation (10) coefficient a1 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.26"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="vehicle.aero.a1[9]" valueReference="3108" description="Relation (10) coefficient a1 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-0.24"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="vehicle.aero.a1[10]" valueReference="3109" description="Relation (10) coefficient a1 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="vehicle.aero.a1[11]" valueReference="3110" description="Relation (10) coefficient a1 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="vehicle.aero.a1[12]" valueReference="3111" description="Relation (10) coefficient a1 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="vehicle.aero.a2[1]" valueReference="3116" description="Relation (10) coefficient a2 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="vehicle.aero.a2[2]" valueReference="3117" description="Relation (10) coefficient a2 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="vehicle.aero.a2[3]" valueReference="3118" description="Relation (10) coefficient a2 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="vehicle.aero.a2[4]" valueReference="3119" description="Relation (10) coefficient a2 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="vehicle.aero.a2[5]" valueReference="3120" description="Relation (10) coefficient a2 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="vehicle.aero.a2[6]" valueReference="3121" description="Relation (10) coefficient a2 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="vehicle.aero.a2[7]" valueReference="3122" description="Relation (10) coefficient a2 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="vehicle.aero.a2[8]" valueReference="3123" description="Relation (10) coefficient a2 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="vehicle.aero.a2[9]" valueReference="3124" description="Relation (10) coefficient a2 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="vehicle.aero.a2[10]" valueReference="3125" description="Relation (10) coefficient a2 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="vehicle.aero.a2[11]" valueReference="3126" description="Relation (10) coefficient a2 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="vehicle.aero.a2[12]" valueReference="3127" description="Relation (10) coefficient a2 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="vehicle.aero.a3[1]" valueReference="3132" description="Relation (10) coefficient a3 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="vehicle.aero.a3[2]" valueReference="3133" description="Relation (10) coefficient a3 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="vehicle.aero.a3[3]" valueReference="3134" description="Relation (10) coefficient a3 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="vehicle.aero.a3[4]" valueReference="3135" description="Relation (10) coefficient a3 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="vehicle.aero.a3[5]" valueReference="3136" description="Relation (10) coefficient a3 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="vehicle.aero.a3[6]" valueReference="3137" description="Relation (10) coefficient a3 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="vehicle.aero.a3[7]" valueReference="3138" description="Relation (10) coefficient a3 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="vehicle.aero.a3[8]" valueReference="3139" description="Relation (10) coefficient a3 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="vehicle.aero.a3[9]" valueReference="3140" description="Relation (10) coefficient a3 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="vehicle.aero.a3[10]" valueReference="3141" description="Relation (10) coefficient a3 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="vehicle.aero.a3[11]" valueReference="3142" description="Relation (10) coefficient a3 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="vehicle.aero.a3[12]" valueReference="3143" description="Relation (10) coefficient a3 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="vehicle.aero.a4[1]" valueReference="3148" description="Relation (10) coefficient a4 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="vehicle.aero.a4[2]" valueReference="3149" description="Relation (10) coefficient a4 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="vehicle.aero.a4[3]" valueReference="3150" description="Relation (10) coefficient a4 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="vehicle.aero.a4[4]" valueReference="3151" description="Relation (10) coefficient a4 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="vehicle.aero.a4[5]" valueReference="3152" description="Relation (10) coefficient a4 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="vehicle.aero.a4[6]" valueReference="3153" description="Relation (10) coefficient a4 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="vehicle.aero.a4[7]" valueReference="3154" description="Relation (10) coefficient a4 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="vehicle.aero.a4[8]" valueReference="3155" description="Relation (10) coefficient a4 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="vehicle.aero.a4[9]" valueReference="3156" description="Relation (10) coefficient a4 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="vehicle.aero.a4[10]" valueReference="3157" description="Relation (10) coefficient a4 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="vehicle.aero.a4[11]" valueReference="3158" description="Relation (10) coefficient a4 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="vehicle.aero.a4[12]" valueReference="3159" description="Relation (10) coefficient a4 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="vehicle.aero.a13[1]" valueReference="3164" description="Relation (10) coefficient a13 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="vehicle.aero.a13[2]" valueReference="3165" description="Relation (10) coefficient a13 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="vehicle.aero.a13[3]" valueReference="3166" description="Relation (10) coefficient a13 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="vehicle.aero.a13[4]" valueReference="3167" description="Relation (10) coefficient a13 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="vehicle.aero.a13[5]" valueReference="3168" description="Relation (10) coefficient a13 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="vehicle.aero.a13[6]" valueReference="3169" description="Relation (10) coefficient a13 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="vehicle.aero.a13[7]" valueReference="3170" description="Relation (10) coefficient a13 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="vehicle.aero.a13[8]" valueReference="3171" description="Relation (10) coefficient a13 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="vehicle.aero.a13[9]" valueReference="3172" description="Relation (10) coefficient a13 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="vehicle.aero.a13[10]" valueReference="3173" description="Relation (10) coefficient a13 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="vehicle.aero.a13[11]" valueReference="3174" description="Relation (10) coefficient a13 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="vehicle.aero.a13[12]" valueReference="3175" description="Relation (10) coefficient a13 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="vehicle.aero.b1[1]" valueReference="3180" description="Relation (10) coefficient b1 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="vehicle.aero.b1[2]" valueReference="3181" description="Relation (10) coefficient b1 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="vehicle.aero.b1[3]" valueReference="3182" description="Relation (10) coefficient b1 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="vehicle.aero.b1[4]" valueReference="3183" description="Relation (10) coefficient b1 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="vehicle.aero.b1[5]" valueReference="3184" description="Relation (10) coefficient b1 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="vehicle.aero.b1[6]" valueReference="3185" description="Relation (10) coefficient b1 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="vehicle.aero.b1[7]" valueReference="3186" description="Relation (10) coefficient b1 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="vehicle.aero.b1[8]" valueReference="3187" description="Relation (10) coefficient b1 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="vehicle.aero.b1[9]" valueReference="3188" description="Relation (10) coefficient b1 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-1.186372"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="vehicle.aero.b1[10]" valueReference="3189" description="Relation (10) coefficient b1 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="vehicle.aero.b1[11]" valueReference="3190" description="Relation (10) coefficient b1 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="vehicle.aero.b1[12]" valueReference="3191" description="Relation (10) coefficient b1 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="vehicle.aero.b2[1]" valueReference="3196" description="Relation (10) coefficient b2 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="vehicle.aero.b2[2]" valueReference="3197" description="Relation (10) coefficient b2 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="vehicle.aero.b2[3]" valueReference="3198" description="Relation (10) coefficient b2 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="vehicle.aero.b2[4]" valueReference="3199" description="Relation (10) coefficient b2 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="vehicle.aero.b2[5]" valueReference="3200" description="Relation (10) coefficient b2 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="vehicle.aero.b2[6]" valueReference="3201" description="Relation (10) coefficient b2 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="vehicle.aero.b2[7]" valueReference="3202" description="Relation (10) coefficient b2 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="vehicle.aero.b2[8]" valueReference="3203" description="Relation (10) coefficient b2 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="vehicle.aero.b2[9]" valueReference="3204" description="Relation (10) coefficient b2 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="vehicle.aero.b2[10]" valueReference="3205" description="Relation (10) coefficient b2 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="vehicle.aero.b2[11]" valueReference="3206" description="Relation (10) coefficient b2 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="vehicle.aero.b2[12]" valueReference="3207" description="Relation (10) coefficient b2 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="vehicle.aero.b3[1]" valueReference="3212" description="Relation (10) coefficient b3 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="vehicle.aero.b3[2]" valueReference="3213" description="Relation (10) coefficient b3 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="vehicle.aero.b3[3]" valueReference="3214" description="Relation (10) coefficient b3 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="vehicle.aero.b3[4]" valueReference="3215" description="Relation (10) coefficient b3 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="vehicle.aero.b3[5]" valueReference="3216" description="Relation (10) coefficient b3 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="vehicle.aero.b3[6]" valueReference="3217" description="Relation (10) coefficient b3 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="vehicle.aero.b3[7]" valueReference="3218" description="Relation (10) coefficient b3 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="vehicle.aero.b3[8]" valueReference="3219" description="Relation (10) coefficient b3 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="vehicle.aero.b3[9]" valueReference="3220" description="Relation (10) coefficient b3 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-29.595657"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="vehicle.aero.b3[10]" valueReference="3221" description="Relation (10) coefficient b3 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="vehicle.aero.b3[11]" valueReference="3222" description="Relation (10) coefficient b3 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="vehicle.aero.b3[12]" valueReference="3223" description="Relation (10) coefficient b3 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="vehicle.aero.b4[1]" valueReference="3228" description="Relation (10) coefficient b4 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="vehicle.aero.b4[2]" valueReference="3229" description="Relation (10) coefficient b4 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="vehicle.aero.b4[3]" valueReference="3230" description="Relation (10) coefficient b4 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="vehicle.aero.b4[4]" valueReference="3231" description="Relation (10) coefficient b4 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="vehicle.aero.b4[5]" valueReference="3232" description="Relation (10) coefficient b4 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="vehicle.aero.b4[6]" valueReference="3233" description="Relation (10) coefficient b4 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="vehicle.aero.b4[7]" valueReference="3234" description="Relation (10) coefficient b4 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="vehicle.aero.b4[8]" valueReference="3235" description="Relation (10) coefficient b4 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="vehicle.aero.b4[9]" valueReference="3236" description="Relation (10) coefficient b4 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="vehicle.aero.b4[10]" valueReference="3237" description="Relation (10) coefficient b4 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="vehicle.aero.b4[11]" valueReference="3238" description="Relation (10) coefficient b4 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="vehicle.aero.b4[12]" valueReference="3239" description="Relation (10) coefficient b4 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="vehicle.aero.c1[1]" valueReference="3244" description="Relation (10) coefficient c1 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="vehicle.aero.c1[2]" valueReference="3245" description="Relation (10) coefficient c1 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="vehicle.aero.c1[3]" valueReference="3246" description="Relation (10) coefficient c1 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="vehicle.aero.c1[4]" valueReference="3247" description="Relation (10) coefficient c1 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="vehicle.aero.c1[5]" valueReference="3248" description="Relation (10) coefficient c1 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="vehicle.aero.c1[6]" valueReference="3249" description="Relation (10) coefficient c1 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="vehicle.aero.c1[7]" valueReference="3250" description="Relation (10) coefficient c1 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="vehicle.aero.c1[8]" valueReference="3251" description="Relation (10) coefficient c1 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="vehicle.aero.c1[9]" valueReference="3252" description="Relation (10) coefficient c1 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="vehicle.aero.c1[10]" valueReference="3253" description="Relation (10) coefficient c1 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="vehicle.aero.c1[11]" valueReference="3254" description="Relation (10) coefficient c1 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="vehicle.aero.c1[12]" valueReference="3255" description="Relation (10) coefficient c1 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="vehicle.aero.c2[1]" valueReference="3260" description="Relation (10) coefficient c2 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="vehicle.aero.c2[2]" valueReference="3261" description="Relation (10) coefficient c2 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="vehicle.aero.c2[3]" valueReference="3262" description="Relation (10) coefficient c2 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="vehicle.aero.c2[4]" valueReference="3263" description="Relation (10) coefficient c2 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="vehicle.aero.c2[5]" valueReference="3264" description="Relation (10) coefficient c2 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="vehicle.aero.c2[6]" valueReference="3265" description="Relation (10) coefficient c2 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="vehicle.aero.c2[7]" valueReference="3266" description="Relation (10) coefficient c2 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="vehicle.aero.c2[8]" valueReference="3267" description="Relation (10) coefficient c2 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="vehicle.aero.c2[9]" valueReference="3268" description="Relation (10) coefficient c2 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="vehicle.aero.c2[10]" valueReference="3269" description="Relation (10) coefficient c2 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="vehicle.aero.c2[11]" valueReference="3270" description="Relation (10) coefficient c2 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="vehicle.aero.c2[12]" valueReference="3271" description="Relation (10) coefficient c2 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="vehicle.aero.c3[1]" valueReference="3276" description="Relation (10) coefficient c3 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="vehicle.aero.c3[2]" valueReference="3277" description="Relation (10) coefficient c3 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="vehicle.aero.c3[3]" valueReference="3278" description="Relation (10) coefficient c3 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="vehicle.aero.c3[4]" valueReference="3279" description="Relation (10) coefficient c3 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="vehicle.aero.c3[5]" valueReference="3280" description="Relation (10) coefficient c3 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="vehicle.aero.c3[6]" valueReference="3281" description="Relation (10) coefficient c3 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="vehicle.aero.c3[7]" valueReference="3282" description="Relation (10) coefficient c3 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="vehicle.aero.c3[8]" valueReference="3283" description="Relation (10) coefficient c3 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="vehicle.aero.c3[9]" valueReference="3284" description="Relation (10) coefficient c3 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="vehicle.aero.c3[10]" valueReference="3285" description="Relation (10) coefficient c3 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="vehicle.aero.c3[11]" valueReference="3286" description="Relation (10) coefficient c3 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="vehicle.aero.c3[12]" valueReference="3287" description="Relation (10) coefficient c3 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="vehicle.aero.c5[1]" valueReference="3292" description="Relation (10) coefficient c5 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="vehicle.aero.c5[2]" valueReference="3293" description="Relation (10) coefficient c5 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="vehicle.aero.c5[3]" valueReference="3294" description="Relation (10) coefficient c5 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="vehicle.aero.c5[4]" valueReference="3295" description="Relation (10) coefficient c5 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="vehicle.aero.c5[5]" valueReference="3296" description="Relation (10) coefficient c5 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="vehicle.aero.c5[6]" valueReference="3297" description="Relation (10) coefficient c5 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="vehicle.aero.c5[7]" valueReference="3298" description="Relation (10) coefficient c5 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="vehicle.aero.c5[8]" valueReference="3299" description="Relation (10) coefficient c5 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="vehicle.aero.c5[9]" valueReference="3300" description="Relation (10) coefficient c5 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="vehicle.aero.c5[10]" valueReference="3301" description="Relation (10) coefficient c5 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="vehicle.aero.c5[11]" valueReference="3302" description="Relation (10) coefficient c5 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="vehicle.aero.c5[12]" valueReference="3303" description="Relation (10) coefficient c5 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="vehicle.aero.d1[1]" valueReference="3308" description="Relation (10) coefficient d1 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="vehicle.aero.d1[2]" valueReference="3309" description="Relation (10) coefficient d1 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="vehicle.aero.d1[3]" valueReference="3310" description="Relation (10) coefficient d1 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="vehicle.aero.d1[4]" valueReference="3311" description="Relation (10) coefficient d1 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="vehicle.aero.d1[5]" valueReference="3312" description="Relation (10) coefficient d1 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="vehicle.aero.d1[6]" valueReference="3313" description="Relation (10) coefficient d1 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="vehicle.aero.d1[7]" valueReference="3314" description="Relation (10) coefficient d1 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="vehicle.aero.d1[8]" valueReference="3315" description="Relation (10) coefficient d1 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="vehicle.aero.d1[9]" valueReference="3316" description="Relation (10) coefficient d1 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-5.190378"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="vehicle.aero.d1[10]" valueReference="3317" description="Relation (10) coefficient d1 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="vehicle.aero.d1[11]" valueReference="3318" description="Relation (10) coefficient d1 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="vehicle.aero.d1[12]" valueReference="3319" description="Relation (10) coefficient d1 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="vehicle.aero.d2[1]" valueReference="3324" description="Relation (10) coefficient d2 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="vehicle.aero.d2[2]" valueReference="3325" description="Relation (10) coefficient d2 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="vehicle.aero.d2[3]" valueReference="3326" description="Relation (10) coefficient d2 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="vehicle.aero.d2[4]" valueReference="3327" description="Relation (10) coefficient d2 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="vehicle.aero.d2[5]" valueReference="3328" description="Relation (10) coefficient d2 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="vehicle.aero.d2[6]" valueReference="3329" description="Relation (10) coefficient d2 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="vehicle.aero.d2[7]" valueReference="3330" description="Relation (10) coefficient d2 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="vehicle.aero.d2[8]" valueReference="3331" description="Relation (10) coefficient d2 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="vehicle.aero.d2[9]" valueReference="3332" description="Relation (10) coefficient d2 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="vehicle.aero.d2[10]" valueReference="3333" description="Relation (10) coefficient d2 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="vehicle.aero.d2[11]" valueReference="3334" description="Relation (10) coefficient d2 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="vehicle.aero.d2[12]" valueReference="3335" description="Relation (10) coefficient d2 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="vehicle.aero.d3[1]" valueReference="3340" description="Relation (10) coefficient d3 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="vehicle.aero.d3[2]" valueReference="3341" description="Relation (10) coefficient d3 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="vehicle.aero.d3[3]" valueReference="3342" description="Relation (10) coefficient d3 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="vehicle.aero.d3[4]" valueReference="3343" description="Relation (10) coefficient d3 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="vehicle.aero.d3[5]" valueReference="3344" description="Relation (10) coefficient d3 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="vehicle.aero.d3[6]" valueReference="3345" description="Relation (10) coefficient d3 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="vehicle.aero.d3[7]" valueReference="3346" description="Relation (10) coefficient d3 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="vehicle.aero.d3[8]" valueReference="3347" description="Relation (10) coefficient d3 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="vehicle.aero.d3[9]" valueReference="3348" description="Relation (10) coefficient d3 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-129.480999"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="vehicle.aero.d3[10]" valueReference="3349" description="Relation (10) coefficient d3 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="vehicle.aero.d3[11]" valueReference="3350" description="Relation (10) coefficient d3 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="vehicle.aero.d3[12]" valueReference="3351" description="Relation (10) coefficient d3 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="vehicle.aero.d4[1]" valueReference="3356" description="Relation (10) coefficient d4 at Mach breakpoint 1 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="vehicle.aero.d4[2]" valueReference="3357" description="Relation (10) coefficient d4 at Mach breakpoint 2 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="vehicle.aero.d4[3]" valueReference="3358" description="Relation (10) coefficient d4 at Mach breakpoint 3 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="vehicle.aero.d4[4]" valueReference="3359" description="Relation (10) coefficient d4 at Mach breakpoint 4 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="vehicle.aero.d4[5]" valueReference="3360" description="Relation (10) coefficient d4 at Mach breakpoint 5 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="vehicle.aero.d4[6]" valueReference="3361" description="Relation (10) coefficient d4 at Mach breakpoint 6 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="vehicle.aero.d4[7]" valueReference="3362" description="Relation (10) coefficient d4 at Mach breakpoint 7 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="vehicle.aero.d4[8]" valueReference="3363" description="Relation (10) coefficient d4 at Mach breakpoint 8 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="vehicle.aero.d4[9]" valueReference="3364" description="Relation (10) coefficient d4 at Mach breakpoint 9 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="-20"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="vehicle.aero.d4[10]" valueReference="3365" description="Relation (10) coefficient d4 at Mach breakpoint 10 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="vehicle.aero.d4[11]" valueReference="3366" description="Relation (10) coefficient d4 at Mach breakpoint 11 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="vehicle.aero.d4[12]" valueReference="3367" description="Relation (10) coefficient d4 at Mach breakpoint 12 (body axes, about the moment reference point)" causality="parameter" variability="fixed">
      <Real min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="state.speed" valueReference="500" description="Model Exchange continuous state &apos;speed&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="state_derivative.speed" valueReference="600" description="Time derivative of state.speed" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="466"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="state.climb_angle" valueReference="501" description="Model Exchange continuous state &apos;climb_angle&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="state_derivative.climb_angle" valueReference="601" description="Time derivative of state.climb_angle" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="468"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="state.track_angle" valueReference="502" description="Model Exchange continuous state &apos;track_angle&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="state_derivative.track_angle" valueReference="602" description="Time derivative of state.track_angle" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="470"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="state.latitude" valueReference="503" description="Model Exchange continuous state &apos;latitude&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="state_derivative.latitude" valueReference="603" description="Time derivative of state.latitude" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="472"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="state.longitude" valueReference="504" description="Model Exchange continuous state &apos;longitude&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="state_derivative.longitude" valueReference="604" description="Time derivative of state.longitude" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="474"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="state.geocentric_altitude" valueReference="505" description="Model Exchange continuous state &apos;geocentric_altitude&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="state_derivative.geocentric_altitude" valueReference="605" description="Time derivative of state.geocentric_altitude" causality="local" variability="continuous">
      <Real unit="m/s" derivative="476"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="state.p" valueReference="506" description="Model Exchange continuous state &apos;p&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="state_derivative.p" valueReference="606" description="Time derivative of state.p" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="478"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="state.q" valueReference="507" description="Model Exchange continuous state &apos;q&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="state_derivative.q" valueReference="607" description="Time derivative of state.q" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="480"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="state.r" valueReference="508" description="Model Exchange continuous state &apos;r&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="state_derivative.r" valueReference="608" description="Time derivative of state.r" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="482"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="state.start.roll" valueReference="509" description="Model Exchange continuous state &apos;start.roll&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="state_derivative.start.roll" valueReference="609" description="Time derivative of state.start.roll" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="484"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="state.start.yaw" valueReference="510" description="Model Exchange continuous state &apos;start.yaw&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="state_derivative.start.yaw" valueReference="610" description="Time derivative of state.start.yaw" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="486"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="state.start.pitch" valueReference="511" description="Model Exchange continuous state &apos;start.pitch&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="state_derivative.start.pitch" valueReference="611" description="Time derivative of state.start.pitch" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="488"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="state.geographic.roll" valueReference="512" description="Model Exchange continuous state &apos;geographic.roll&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="state_derivative.geographic.roll" valueReference="612" description="Time derivative of state.geographic.roll" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="490"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="state.geographic.yaw" valueReference="513" description="Model Exchange continuous state &apos;geographic.yaw&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="state_derivative.geographic.yaw" valueReference="613" description="Time derivative of state.geographic.yaw" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="492"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="state.geographic.pitch" valueReference="514" description="Model Exchange continuous state &apos;geographic.pitch&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="state_derivative.geographic.pitch" valueReference="614" description="Time derivative of state.geographic.pitch" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="494"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="state.bank" valueReference="515" description="Model Exchange continuous state &apos;bank&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="state_derivative.bank" valueReference="615" description="Time derivative of state.bank" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="496"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="state.sideslip" valueReference="516" description="Model Exchange continuous state &apos;sideslip&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="state_derivative.sideslip" valueReference="616" description="Time derivative of state.sideslip" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="498"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="state.incidence" valueReference="517" description="Model Exchange continuous state &apos;incidence&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="state_derivative.incidence" valueReference="617" description="Time derivative of state.incidence" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="500"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="state.delta_l" valueReference="518" description="Model Exchange continuous state &apos;delta_l&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="state_derivative.delta_l" valueReference="618" description="Time derivative of state.delta_l" causality="local" variability="continuous">
      <Real unit="1/s" derivative="502"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="state.delta_m" valueReference="519" description="Model Exchange continuous state &apos;delta_m&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="state_derivative.delta_m" valueReference="619" description="Time derivative of state.delta_m" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="504"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="state.delta_n" valueReference="520" description="Model Exchange continuous state &apos;delta_n&apos; (the paper&apos;s formulation; held while the Cartesian one is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="state_derivative.delta_n" valueReference="620" description="Time derivative of state.delta_n" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="506"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="state.cartesian.position_eci_from_entry.x" valueReference="521" description="Model Exchange continuous state &apos;cartesian.position_eci_from_entry.x&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="state_derivative.cartesian.position_eci_from_entry.x" valueReference="621" description="Time derivative of state.cartesian.position_eci_from_entry.x" causality="local" variability="continuous">
      <Real unit="m/s" derivative="508"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="state.cartesian.position_eci_from_entry.y" valueReference="522" description="Model Exchange continuous state &apos;cartesian.position_eci_from_entry.y&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="state_derivative.cartesian.position_eci_from_entry.y" valueReference="622" description="Time derivative of state.cartesian.position_eci_from_entry.y" causality="local" variability="continuous">
      <Real unit="m/s" derivative="510"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="state.cartesian.position_eci_from_entry.z" valueReference="523" description="Model Exchange continuous state &apos;cartesian.position_eci_from_entry.z&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="state_derivative.cartesian.position_eci_from_entry.z" valueReference="623" description="Time derivative of state.cartesian.position_eci_from_entry.z" causality="local" variability="continuous">
      <Real unit="m/s" derivative="512"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="state.cartesian.velocity_eci.x" valueReference="524" description="Model Exchange continuous state &apos;cartesian.velocity_eci.x&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="state_derivative.cartesian.velocity_eci.x" valueReference="624" description="Time derivative of state.cartesian.velocity_eci.x" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="514"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="state.cartesian.velocity_eci.y" valueReference="525" description="Model Exchange continuous state &apos;cartesian.velocity_eci.y&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="state_derivative.cartesian.velocity_eci.y" valueReference="625" description="Time derivative of state.cartesian.velocity_eci.y" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="516"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="state.cartesian.velocity_eci.z" valueReference="526" description="Model Exchange continuous state &apos;cartesian.velocity_eci.z&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="state_derivative.cartesian.velocity_eci.z" valueReference="626" description="Time derivative of state.cartesian.velocity_eci.z" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="518"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="state.cartesian.quaternion.w" valueReference="527" description="Model Exchange continuous state &apos;cartesian.quaternion.w&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="state_derivative.cartesian.quaternion.w" valueReference="627" description="Time derivative of state.cartesian.quaternion.w" causality="local" variability="continuous">
      <Real unit="1/s" derivative="520"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="state.cartesian.quaternion.x" valueReference="528" description="Model Exchange continuous state &apos;cartesian.quaternion.x&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="state_derivative.cartesian.quaternion.x" valueReference="628" description="Time derivative of state.cartesian.quaternion.x" causality="local" variability="continuous">
      <Real unit="1/s" derivative="522"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="state.cartesian.quaternion.y" valueReference="529" description="Model Exchange continuous state &apos;cartesian.quaternion.y&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="state_derivative.cartesian.quaternion.y" valueReference="629" description="Time derivative of state.cartesian.quaternion.y" causality="local" variability="continuous">
      <Real unit="1/s" derivative="524"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="state.cartesian.quaternion.z" valueReference="530" description="Model Exchange continuous state &apos;cartesian.quaternion.z&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="state_derivative.cartesian.quaternion.z" valueReference="630" description="Time derivative of state.cartesian.quaternion.z" causality="local" variability="continuous">
      <Real unit="1/s" derivative="526"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="state.cartesian.p" valueReference="531" description="Model Exchange continuous state &apos;cartesian.p&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="state_derivative.cartesian.p" valueReference="631" description="Time derivative of state.cartesian.p" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="528"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="state.cartesian.q" valueReference="532" description="Model Exchange continuous state &apos;cartesian.q&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="state_derivative.cartesian.q" valueReference="632" description="Time derivative of state.cartesian.q" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="530"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="state.cartesian.r" valueReference="533" description="Model Exchange continuous state &apos;cartesian.r&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="state_derivative.cartesian.r" valueReference="633" description="Time derivative of state.cartesian.r" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="532"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="state.cartesian.delta_l" valueReference="534" description="Model Exchange continuous state &apos;cartesian.delta_l&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="state_derivative.cartesian.delta_l" valueReference="634" description="Time derivative of state.cartesian.delta_l" causality="local" variability="continuous">
      <Real unit="1/s" derivative="534"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="state.cartesian.delta_m" valueReference="535" description="Model Exchange continuous state &apos;cartesian.delta_m&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="state_derivative.cartesian.delta_m" valueReference="635" description="Time derivative of state.cartesian.delta_m" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="536"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="state.cartesian.delta_n" valueReference="536" description="Model Exchange continuous state &apos;cartesian.delta_n&apos; (the Cartesian formulation (below formulation.cartesian_below_horizontal_speed); held while the paper&apos;s is active)" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="state_derivative.cartesian.delta_n" valueReference="636" description="Time derivative of state.cartesian.delta_n" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="538"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="3" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="4" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="5" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="6" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="7" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="8" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="9" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="10" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="11" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="12" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="13" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="14" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="15" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="16" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="17" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="18" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="19" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="20" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="21" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="22" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="23" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="24" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="25" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="26" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="27" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="28" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="29" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="30" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="31" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="32" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="33" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="34" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="35" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="36" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="37" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="38" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="39" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="40" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="41" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="42" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="43" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="44" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="45" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="46" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="47" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="48" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="49" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="50" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="51" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="52" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="53" dependencies="466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516 518 520 522 524 526 528 530 532 534 536 538"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="467"/>
      <Unknown index="469"/>
      <Unknown index="471"/>
      <Unknown index="473"/>
      <Unknown index="475"/>
      <Unknown index="477"/>
      <Unknown index="479"/>
      <Unknown index="481"/>
      <Unknown index="483"/>
      <Unknown index="485"/>
      <Unknown index="487"/>
      <Unknown index="489"/>
      <Unknown index="491"/>
      <Unknown index="493"/>
      <Unknown index="495"/>
      <Unknown index="497"/>
      <Unknown index="499"/>
      <Unknown index="501"/>
      <Unknown index="503"/>
      <Unknown index="505"/>
      <Unknown index="507"/>
      <Unknown index="509"/>
      <Unknown index="511"/>
      <Unknown index="513"/>
      <Unknown index="515"/>
      <Unknown index="517"/>
      <Unknown index="519"/>
      <Unknown index="521"/>
      <Unknown index="523"/>
      <Unknown index="525"/>
      <Unknown index="527"/>
      <Unknown index="529"/>
      <Unknown index="531"/>
      <Unknown index="533"/>
      <Unknown index="535"/>
      <Unknown index="537"/>
      <Unknown index="539"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="3" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="4" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="5" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="6" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="7" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="8" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="9" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="10" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="11" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="12" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="13" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="14" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="15" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="16" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="17" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="18" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="19" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="20" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="21" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="22" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="23" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="24" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="25" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="26" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="27" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="28" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="29" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="30" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="31" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="32" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="33" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="34" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="35" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="36" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="37" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="38" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="39" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="40" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="41" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="42" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="43" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="44" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="45" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="46" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="47" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="48" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="49" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="50" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="51" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="52" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="53" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="54" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="55" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
