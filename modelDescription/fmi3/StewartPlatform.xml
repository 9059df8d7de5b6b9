<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="StewartPlatform" instantiationToken="{acadab9a-9f60-502d-b44a-fb7eb05cdaf6}" description="Hydraulic 6-DOF Stewart platform: 13-body mechanics and six valve-controlled unsymmetrical cylinders" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 3.0 layer)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="StewartPlatform" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="StewartPlatform" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000"/>
    </Unit>
    <Unit name="m/V">
      <BaseUnit kg="-1" m="-1" s="3" A="1"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, rejected values, failed steps (always logged)"/>
    <Category name="logStatusWarning" description="Warnings from the model, e.g. a leg reaching an end stop (always logged)"/>
    <Category name="logEvents" description="Model events: initialization summary and similar notices"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="206" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="u" valueReference="0" description="Servo-valve command" causality="input" variability="continuous" start="0 0 0 0 0 0" unit="V" min="-100" max="100">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="force_cmd" valueReference="6" description="Actuator force along leg 1, used when actuation = 1" causality="input" variability="continuous" start="0 0 0 0 0 0" unit="N" displayUnit="kN" min="-100000000" max="100000000">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="wrench_ext[1]" valueReference="12" description="External force x on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N" displayUnit="kN" min="-1000000000" max="1000000000"/>
    <Float64 name="wrench_ext[2]" valueReference="13" description="External force y on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N" displayUnit="kN" min="-1000000000" max="1000000000"/>
    <Float64 name="wrench_ext[3]" valueReference="14" description="External force z on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N" displayUnit="kN" min="-1000000000" max="1000000000"/>
    <Float64 name="wrench_ext[4]" valueReference="15" description="External torque x on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N.m" min="-100000000000" max="100000000000"/>
    <Float64 name="wrench_ext[5]" valueReference="16" description="External torque y on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N.m" min="-100000000000" max="100000000000"/>
    <Float64 name="wrench_ext[6]" valueReference="17" description="External torque z on the platform at its COM, in L" causality="input" variability="continuous" start="0" unit="N.m" min="-100000000000" max="100000000000"/>
    <Float64 name="length" valueReference="18" description="Joint-to-joint leg length (LVDT sensor value)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="length_dot" valueReference="24" description="Leg length rate" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pA" valueReference="30" description="Cap-side chamber pressure (sensor value)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pB" valueReference="36" description="Rod-side chamber pressure (sensor value)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="force" valueReference="42" description="Actuator force along the leg (positive pushes the platform away)" causality="output" variability="continuous" initial="calculated" unit="N" displayUnit="kN">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="spool" valueReference="48" description="Spool position / xv_max" causality="output" variability="continuous" initial="calculated" unit="1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pose[1]" valueReference="54" description="True platform pose, x" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[2]" valueReference="55" description="True platform pose, y" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[3]" valueReference="56" description="True platform pose, z" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[4]" valueReference="57" description="True platform pose, roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose[5]" valueReference="58" description="True platform pose, pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose[6]" valueReference="59" description="True platform pose, yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_dot[1]" valueReference="60" description="True platform pose rate, x" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_dot[2]" valueReference="61" description="True platform pose rate, y" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_dot[3]" valueReference="62" description="True platform pose rate, z" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_dot[4]" valueReference="63" description="True platform pose rate, roll" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pose_dot[5]" valueReference="64" description="True platform pose rate, pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pose_dot[6]" valueReference="65" description="True platform pose rate, yaw" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Int32 name="actuation" valueReference="66" description="0: hydraulic (valves drive the legs); 1: force_cmd drives the mechanics directly, bypassing hydraulics and friction" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Float64 name="R_u" valueReference="67" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact" start="0.56" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="R_d" valueReference="68" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact" start="1.2" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="alpha_u" valueReference="69" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="alpha_d" valueReference="70" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="z_a" valueReference="71" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="l0" valueReference="72" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact" start="1.83" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stroke" valueReference="73" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact" start="0.74" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="m_p" valueReference="74" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact" start="137" unit="kg" min="0.001" max="1000000"/>
    <Float64 name="I_p" valueReference="75" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact" start="12 12 21" unit="kg.m2" min="1e-6" max="1000000">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="m_a" valueReference="78" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact" start="15" unit="kg" min="0" max="100000"/>
    <Float64 name="e_a" valueReference="79" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="I_a" valueReference="80" description="Rod inertia" causality="parameter" variability="fixed" initial="exact" start="0.004 1.3" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="m_b" valueReference="82" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact" start="30" unit="kg" min="0" max="100000"/>
    <Float64 name="e_b" valueReference="83" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="I_b" valueReference="84" description="Cylinder inertia" causality="parameter" variability="fixed" initial="exact" start="0.05 2.5" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="g" valueReference="86" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact" start="9.81" unit="m/s2" min="0" max="100"/>
    <Float64 name="A1" valueReference="87" description="Cap-side piston area" causality="parameter" variability="fixed" initial="exact" start="0.0031" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="A2" valueReference="88" description="Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact" start="0.0015" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="p_s" valueReference="89" description="Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="7300000" unit="Pa" displayUnit="bar" min="100000" max="100000000"/>
    <Float64 name="p_t" valueReference="90" description="Tank pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="0" unit="Pa" displayUnit="bar" min="-100000" max="10000000"/>
    <Float64 name="E" valueReference="91" description="Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact" start="700000000" unit="Pa" displayUnit="bar" min="10000000" max="10000000000"/>
    <Float64 name="rho" valueReference="92" description="Oil density" causality="parameter" variability="fixed" initial="exact" start="870" unit="kg/m3" min="500" max="1500"/>
    <Float64 name="V_0A" valueReference="93" description="Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="V_0B" valueReference="94" description="Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="C_d" valueReference="95" description="Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact" start="0.61" unit="1" min="0.1" max="1"/>
    <Float64 name="w" valueReference="96" description="Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact" start="0.0305" unit="m" displayUnit="mm" min="0.0001" max="1"/>
    <Float64 name="xv_max" valueReference="97" description="Spool travel to its limit" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m" displayUnit="mm" min="1e-5" max="0.1"/>
    <Float64 name="k_0" valueReference="98" description="Static spool gain" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m/V" min="1e-7" max="0.1"/>
    <Float64 name="u_max" valueReference="99" description="Valve command saturation" causality="parameter" variability="fixed" initial="exact" start="10" unit="V" min="0.1" max="100"/>
    <Float64 name="omega_v" valueReference="100" description="Spool natural frequency" causality="parameter" variability="fixed" initial="exact" start="502.6548245743669" unit="rad/s" displayUnit="deg/s" min="1" max="100000"/>
    <Float64 name="zeta_v" valueReference="101" description="Spool damping ratio" causality="parameter" variability="fixed" initial="exact" start="0.7" unit="1" min="0.01" max="10"/>
    <Float64 name="C_ip" valueReference="102" description="Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact" start="2e-13" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="C_ep" valueReference="103" description="External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact" start="0" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="F_c" valueReference="104" description="Coulomb friction" causality="parameter" variability="fixed" initial="exact" start="150" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="F_s" valueReference="105" description="Static (breakaway) friction" causality="parameter" variability="fixed" initial="exact" start="250" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="v_s" valueReference="106" description="Stribeck velocity" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="m/s" displayUnit="mm/s" min="1e-5" max="10"/>
    <Float64 name="v_eps" valueReference="107" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m/s" displayUnit="mm/s" min="1e-6" max="1"/>
    <Float64 name="b" valueReference="108" description="Viscous friction" causality="parameter" variability="fixed" initial="exact" start="800" unit="N.s/m" min="0" max="1000000"/>
    <Float64 name="p_transition" valueReference="109" description="Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)" causality="parameter" variability="fixed" initial="exact" start="100000" unit="Pa" displayUnit="bar" min="100" max="1000000"/>
    <Float64 name="p_cav" valueReference="110" description="Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)" causality="parameter" variability="fixed" initial="exact" start="-100000" unit="Pa" displayUnit="bar" min="-101325" max="0"/>
    <Float64 name="cavitation_band" valueReference="111" description="Band above p_cav in which the bulk modulus falls from E to 0 (proposed)" causality="parameter" variability="fixed" initial="exact" start="200000" unit="Pa" displayUnit="bar" min="1000" max="1000000"/>
    <Float64 name="relief_margin" valueReference="112" description="Port relief valves crack at p_s + relief_margin (proposed)" causality="parameter" variability="fixed" initial="exact" start="500000" unit="Pa" displayUnit="bar" min="0" max="10000000"/>
    <Float64 name="relief_gain" valueReference="113" description="Relief flow per pressure above cracking; 0 disables (proposed)" causality="parameter" variability="fixed" initial="exact" start="1.67e-9" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="k_stop" valueReference="114" description="End-stop cushion stiffness outside [0, stroke] (proposed)" causality="parameter" variability="fixed" initial="exact" start="100000000" unit="N/m" min="100000" max="10000000000"/>
    <Float64 name="c_stop" valueReference="115" description="End-stop cushion damping (proposed)" causality="parameter" variability="fixed" initial="exact" start="200000" unit="N.s/m" min="0" max="100000000"/>
    <Float64 name="stop_damping_depth" valueReference="116" description="Penetration over which the cushion damping fades in (proposed)" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m" displayUnit="mm" min="1e-6" max="0.01"/>
    <Float64 name="omega_spool_stop" valueReference="117" description="Natural frequency of the spool's limit spring beyond xv_max (proposed)" causality="parameter" variability="fixed" initial="exact" start="5026.548245743669" unit="rad/s" displayUnit="deg/s" min="1" max="1000000"/>
    <Float64 name="pose_start[1]" valueReference="118" description="Initial pose (at rest, statically held), x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="pose_start[2]" valueReference="119" description="Initial pose (at rest, statically held), y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="pose_start[3]" valueReference="120" description="Initial pose (at rest, statically held), z" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="pose_start[4]" valueReference="121" description="Initial pose (at rest, statically held), roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="pose_start[5]" valueReference="122" description="Initial pose (at rest, statically held), pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="pose_start[6]" valueReference="123" description="Initial pose (at rest, statically held), yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="sigma_length" valueReference="124" description="Standard deviation of the length sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0" max="0.01"/>
    <Float64 name="sigma_pressure" valueReference="125" description="Standard deviation of the pressure sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact" start="0" unit="Pa" displayUnit="bar" min="0" max="1000000"/>
    <Int32 name="noise_seed" valueReference="126" description="Seed of the sensor noise: same seed, same noise" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="2147483647"/>
    <Float64 name="tolerance" valueReference="127" description="Integrator local error tolerance, relative to 1 m, 1 m/s, xv_max, p_s (1e-6 meets 1 µm / 0.1 % on the roll test with margins ≈ 17× / 16×)" causality="parameter" variability="fixed" initial="exact" start="1e-6" unit="1" min="1e-12" max="0.01"/>
    <Float64 name="macro_step" valueReference="128" description="Longest interval over which the 13-body mass matrix, Coriolis and gravity terms are held (hydraulic mode)" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="s" displayUnit="ms" min="1e-5" max="0.01"/>
    <Int32 name="max_rhs_per_ms" valueReference="129" description="Work budget of fmi3DoStep: right-hand-side evaluations per ms of communication step (the project's scenarios need 4-20, the valves slammed into the end stops 5.7); past it the step is discarded with a message naming what limited it" causality="parameter" variability="fixed" initial="exact" start="10000" min="100" max="2147483647"/>
    <Int32 name="integrator" valueReference="130" description="0: adaptive (error-controlled, fastest on average, cost varies with the motion); 1: fixed, the real-time mode (ROS34PW2 at fixed steps h_fixed, no rejection: 4 right-hand sides per step whatever the motion; tolerance and max_rhs_per_ms then do not apply; accuracy in docs/PERFORMANCE.md)" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Float64 name="h_fixed" valueReference="131" description="Step of the real-time mode (integrator = 1), default 0.5 ms (8 right-hand sides per ms); each macro_step is split into ceil(macro_step / h_fixed) equal steps, so steps longer than macro_step or the communication step are shortened to them" causality="parameter" variability="fixed" initial="exact" start="0.0005" unit="s" displayUnit="ms" min="1e-5" max="0.01"/>
    <Float64 name="state.position[1]" valueReference="132" description="Continuous state: platform position x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="1"/>
    <Float64 name="state.position[2]" valueReference="133" description="Continuous state: platform position y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="1"/>
    <Float64 name="state.position[3]" valueReference="134" description="Continuous state: platform position z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="1"/>
    <Float64 name="state.quaternion[1]" valueReference="135" description="Continuous state: platform quaternion w (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1"/>
    <Float64 name="state.quaternion[2]" valueReference="136" description="Continuous state: platform quaternion i (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1"/>
    <Float64 name="state.quaternion[3]" valueReference="137" description="Continuous state: platform quaternion j (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1"/>
    <Float64 name="state.quaternion[4]" valueReference="138" description="Continuous state: platform quaternion k (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1"/>
    <Float64 name="state.velocity[1]" valueReference="139" description="Continuous state: platform velocity x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="1"/>
    <Float64 name="state.velocity[2]" valueReference="140" description="Continuous state: platform velocity y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="1"/>
    <Float64 name="state.velocity[3]" valueReference="141" description="Continuous state: platform velocity z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="1"/>
    <Float64 name="state.omega[1]" valueReference="142" description="Continuous state: platform angular velocity x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="state.omega[2]" valueReference="143" description="Continuous state: platform angular velocity y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="state.omega[3]" valueReference="144" description="Continuous state: platform angular velocity z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="state.leg[1].x_v" valueReference="145" description="Continuous state: leg 1 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[1].v_v" valueReference="146" description="Continuous state: leg 1 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[1].pA" valueReference="147" description="Continuous state: leg 1 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[1].pB" valueReference="148" description="Continuous state: leg 1 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[2].x_v" valueReference="149" description="Continuous state: leg 2 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[2].v_v" valueReference="150" description="Continuous state: leg 2 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[2].pA" valueReference="151" description="Continuous state: leg 2 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[2].pB" valueReference="152" description="Continuous state: leg 2 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[3].x_v" valueReference="153" description="Continuous state: leg 3 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[3].v_v" valueReference="154" description="Continuous state: leg 3 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[3].pA" valueReference="155" description="Continuous state: leg 3 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[3].pB" valueReference="156" description="Continuous state: leg 3 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[4].x_v" valueReference="157" description="Continuous state: leg 4 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[4].v_v" valueReference="158" description="Continuous state: leg 4 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[4].pA" valueReference="159" description="Continuous state: leg 4 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[4].pB" valueReference="160" description="Continuous state: leg 4 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[5].x_v" valueReference="161" description="Continuous state: leg 5 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[5].v_v" valueReference="162" description="Continuous state: leg 5 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[5].pA" valueReference="163" description="Continuous state: leg 5 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[5].pB" valueReference="164" description="Continuous state: leg 5 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[6].x_v" valueReference="165" description="Continuous state: leg 6 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m" displayUnit="mm" nominal="0.001"/>
    <Float64 name="state.leg[6].v_v" valueReference="166" description="Continuous state: leg 6 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    <Float64 name="state.leg[6].pA" valueReference="167" description="Continuous state: leg 6 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="state.leg[6].pB" valueReference="168" description="Continuous state: leg 6 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar" nominal="7300000"/>
    <Float64 name="der(state.position[1])" valueReference="169" description="Time derivative of platform position x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="132"/>
    <Float64 name="der(state.position[2])" valueReference="170" description="Time derivative of platform position y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="133"/>
    <Float64 name="der(state.position[3])" valueReference="171" description="Time derivative of platform position z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="134"/>
    <Float64 name="der(state.quaternion[1])" valueReference="172" description="Time derivative of platform quaternion w (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="135"/>
    <Float64 name="der(state.quaternion[2])" valueReference="173" description="Time derivative of platform quaternion i (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="136"/>
    <Float64 name="der(state.quaternion[3])" valueReference="174" description="Time derivative of platform quaternion j (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="137"/>
    <Float64 name="der(state.quaternion[4])" valueReference="175" description="Time derivative of platform quaternion k (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="138"/>
    <Float64 name="der(state.velocity[1])" valueReference="176" description="Time derivative of platform velocity x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="139"/>
    <Float64 name="der(state.velocity[2])" valueReference="177" description="Time derivative of platform velocity y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="140"/>
    <Float64 name="der(state.velocity[3])" valueReference="178" description="Time derivative of platform velocity z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="141"/>
    <Float64 name="der(state.omega[1])" valueReference="179" description="Time derivative of platform angular velocity x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="142"/>
    <Float64 name="der(state.omega[2])" valueReference="180" description="Time derivative of platform angular velocity y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="143"/>
    <Float64 name="der(state.omega[3])" valueReference="181" description="Time derivative of platform angular velocity z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="144"/>
    <Float64 name="der(state.leg[1].x_v)" valueReference="182" description="Time derivative of leg 1 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="145"/>
    <Float64 name="der(state.leg[1].v_v)" valueReference="183" description="Time derivative of leg 1 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="146"/>
    <Float64 name="der(state.leg[1].pA)" valueReference="184" description="Time derivative of leg 1 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="147"/>
    <Float64 name="der(state.leg[1].pB)" valueReference="185" description="Time derivative of leg 1 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="148"/>
    <Float64 name="der(state.leg[2].x_v)" valueReference="186" description="Time derivative of leg 2 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="149"/>
    <Float64 name="der(state.leg[2].v_v)" valueReference="187" description="Time derivative of leg 2 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="150"/>
    <Float64 name="der(state.leg[2].pA)" valueReference="188" description="Time derivative of leg 2 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="151"/>
    <Float64 name="der(state.leg[2].pB)" valueReference="189" description="Time derivative of leg 2 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="152"/>
    <Float64 name="der(state.leg[3].x_v)" valueReference="190" description="Time derivative of leg 3 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="153"/>
    <Float64 name="der(state.leg[3].v_v)" valueReference="191" description="Time derivative of leg 3 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="154"/>
    <Float64 name="der(state.leg[3].pA)" valueReference="192" description="Time derivative of leg 3 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="155"/>
    <Float64 name="der(state.leg[3].pB)" valueReference="193" description="Time derivative of leg 3 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="156"/>
    <Float64 name="der(state.leg[4].x_v)" valueReference="194" description="Time derivative of leg 4 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="157"/>
    <Float64 name="der(state.leg[4].v_v)" valueReference="195" description="Time derivative of leg 4 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="158"/>
    <Float64 name="der(state.leg[4].pA)" valueReference="196" description="Time derivative of leg 4 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="159"/>
    <Float64 name="der(state.leg[4].pB)" valueReference="197" description="Time derivative of leg 4 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="160"/>
    <Float64 name="der(state.leg[5].x_v)" valueReference="198" description="Time derivative of leg 5 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="161"/>
    <Float64 name="der(state.leg[5].v_v)" valueReference="199" description="Time derivative of leg 5 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="162"/>
    <Float64 name="der(state.leg[5].pA)" valueReference="200" description="Time derivative of leg 5 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="163"/>
    <Float64 name="der(state.leg[5].pB)" valueReference="201" description="Time derivative of leg 5 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="164"/>
    <Float64 name="der(state.leg[6].x_v)" valueReference="202" description="Time derivative of leg 6 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s" derivative="165"/>
    <Float64 name="der(state.leg[6].v_v)" valueReference="203" description="Time derivative of leg 6 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="166"/>
    <Float64 name="der(state.leg[6].pA)" valueReference="204" description="Time derivative of leg 6 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="167"/>
    <Float64 name="der(state.leg[6].pB)" valueReference="205" description="Time derivative of leg 6 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="168"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="18" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="24" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="30" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="36" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="42" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="48" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="54" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="55" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="56" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="57" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="58" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="59" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="60" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="61" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="62" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="63" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="64" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <Output valueReference="65" dependencies="132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168"/>
    <ContinuousStateDerivative valueReference="169"/>
    <ContinuousStateDerivative valueReference="170"/>
    <ContinuousStateDerivative valueReference="171"/>
    <ContinuousStateDerivative valueReference="172"/>
    <ContinuousStateDerivative valueReference="173"/>
    <ContinuousStateDerivative valueReference="174"/>
    <ContinuousStateDerivative valueReference="175"/>
    <ContinuousStateDerivative valueReference="176"/>
    <ContinuousStateDerivative valueReference="177"/>
    <ContinuousStateDerivative valueReference="178"/>
    <ContinuousStateDerivative valueReference="179"/>
    <ContinuousStateDerivative valueReference="180"/>
    <ContinuousStateDerivative valueReference="181"/>
    <ContinuousStateDerivative valueReference="182"/>
    <ContinuousStateDerivative valueReference="183"/>
    <ContinuousStateDerivative valueReference="184"/>
    <ContinuousStateDerivative valueReference="185"/>
    <ContinuousStateDerivative valueReference="186"/>
    <ContinuousStateDerivative valueReference="187"/>
    <ContinuousStateDerivative valueReference="188"/>
    <ContinuousStateDerivative valueReference="189"/>
    <ContinuousStateDerivative valueReference="190"/>
    <ContinuousStateDerivative valueReference="191"/>
    <ContinuousStateDerivative valueReference="192"/>
    <ContinuousStateDerivative valueReference="193"/>
    <ContinuousStateDerivative valueReference="194"/>
    <ContinuousStateDerivative valueReference="195"/>
    <ContinuousStateDerivative valueReference="196"/>
    <ContinuousStateDerivative valueReference="197"/>
    <ContinuousStateDerivative valueReference="198"/>
    <ContinuousStateDerivative valueReference="199"/>
    <ContinuousStateDerivative valueReference="200"/>
    <ContinuousStateDerivative valueReference="201"/>
    <ContinuousStateDerivative valueReference="202"/>
    <ContinuousStateDerivative valueReference="203"/>
    <ContinuousStateDerivative valueReference="204"/>
    <ContinuousStateDerivative valueReference="205"/>
    <InitialUnknown valueReference="18" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="24" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="30" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="36" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="42" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="48" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="54" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="55" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="56" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="57" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="58" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="59" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="60" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="61" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="62" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="63" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="64" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="65" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="132" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="133" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="134" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="135" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="136" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="137" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="138" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="139" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="140" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="141" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="142" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="143" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="144" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="145" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="146" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="147" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="148" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="149" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="150" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="151" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="152" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="153" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="154" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="155" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="156" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="157" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="158" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="159" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="160" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="161" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="162" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="163" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="164" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="165" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="166" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="167" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="168" dependencies="6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="169" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="170" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="171" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="172" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="173" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="174" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="175" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="176" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="177" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="178" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="179" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="180" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="181" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="182" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="183" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="184" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="185" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="186" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="187" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="188" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="189" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="190" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="191" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="192" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="193" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="194" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="195" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="196" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="197" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="198" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="199" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="200" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="201" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="202" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="203" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="204" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
    <InitialUnknown valueReference="205" dependencies="0 6 12 13 14 15 16 17 66 67 68 69 70 71 72 73 74 75 78 79 80 82 83 84 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131"/>
  </ModelStructure>
</fmiModelDescription>
