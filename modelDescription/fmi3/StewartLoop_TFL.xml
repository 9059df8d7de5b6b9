<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="StewartLoop_TFL" instantiationToken="{3f287b60-02d3-5d7f-9345-a94ece6751f4}" description="The closed loop Trajectory -&gt; TFL (traditional feedback linearization) -&gt; StewartPlatform as one Co-Simulation FMU, Gauss-Seidel at h_inner" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 3.0 layer)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="StewartLoop_TFL" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="m3/(s.V)">
      <BaseUnit kg="-1" m="1" s="2" A="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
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
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, rejected values, failed steps (always logged)"/>
    <Category name="logStatusWarning" description="Warnings from the model, e.g. a leg reaching an end stop (always logged)"/>
    <Category name="logEvents" description="Model events: initialization summary and similar notices"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="189" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pose[1]" valueReference="0" description="True platform pose, x" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[2]" valueReference="1" description="True platform pose, y" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[3]" valueReference="2" description="True platform pose, z" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose[4]" valueReference="3" description="True platform pose, roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose[5]" valueReference="4" description="True platform pose, pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose[6]" valueReference="5" description="True platform pose, yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="length" valueReference="6" description="Joint-to-joint leg length (LVDT sensor value)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pA" valueReference="12" description="Cap-side chamber pressure (sensor value)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pB" valueReference="18" description="Rod-side chamber pressure (sensor value)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="u" valueReference="24" description="Valve command of leg 1" causality="output" variability="discrete" initial="calculated" unit="V" min="-100" max="100">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pose_ref[1]" valueReference="30" description="Reference pose, surge x" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[2]" valueReference="31" description="Reference pose, sway y" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[3]" valueReference="32" description="Reference pose, heave z" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[4]" valueReference="33" description="Reference pose, roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_ref[5]" valueReference="34" description="Reference pose, pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_ref[6]" valueReference="35" description="Reference pose, yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="spool" valueReference="36" description="Spool position / xv_max" causality="output" variability="continuous" initial="calculated" unit="1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="force" valueReference="42" description="Actuator force along the leg (positive pushes the platform away)" causality="output" variability="continuous" initial="calculated" unit="N" displayUnit="kN">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="length_ref" valueReference="48" description="Desired length of leg 1 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="h_inner" valueReference="54" description="Inner step: the controller's sample time and the plant's step; communication steps are whole multiples of it" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="s" displayUnit="ms" min="1e-6" max="1"/>
    <Float64 name="trajectory.amplitude[1]" valueReference="55" description="Sinusoid amplitude, surge x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="trajectory.amplitude[2]" valueReference="56" description="Sinusoid amplitude, sway y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="trajectory.amplitude[3]" valueReference="57" description="Sinusoid amplitude, heave z" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="trajectory.amplitude[4]" valueReference="58" description="Sinusoid amplitude, roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="trajectory.amplitude[5]" valueReference="59" description="Sinusoid amplitude, pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="trajectory.amplitude[6]" valueReference="60" description="Sinusoid amplitude, yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="trajectory.frequency" valueReference="61" description="Sinusoid frequency" causality="parameter" variability="fixed" initial="exact" start="2.5 1 3 1.5 1 2" unit="Hz" min="0" max="1000">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="trajectory.phase" valueReference="67" description="Sinusoid phase at t = 0" causality="parameter" variability="fixed" initial="exact" start="0 0 0 0 0 0" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="trajectory.offset[1]" valueReference="73" description="Constant offset, surge x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="trajectory.offset[2]" valueReference="74" description="Constant offset, sway y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="trajectory.offset[3]" valueReference="75" description="Constant offset, heave z" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="trajectory.offset[4]" valueReference="76" description="Constant offset, roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="trajectory.offset[5]" valueReference="77" description="Constant offset, pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="trajectory.offset[6]" valueReference="78" description="Constant offset, yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="trajectory.ramp_time" valueReference="79" description="Duration of the smooth fade-in of the amplitude" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="s" displayUnit="ms" min="0" max="1000"/>
    <Float64 name="tfl.R_u" valueReference="80" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact" start="0.56" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="tfl.R_d" valueReference="81" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact" start="1.2" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="tfl.alpha_u" valueReference="82" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="tfl.alpha_d" valueReference="83" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="tfl.z_a" valueReference="84" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="tfl.l0" valueReference="85" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact" start="1.83" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="tfl.stroke" valueReference="86" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact" start="0.74" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="tfl.A1" valueReference="87" description="Controller's nominal value: Cap-side piston area" causality="parameter" variability="fixed" initial="exact" start="0.0031" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="tfl.A2" valueReference="88" description="Controller's nominal value: Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact" start="0.0015" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="tfl.p_s" valueReference="89" description="Controller's nominal value: Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="7300000" unit="Pa" displayUnit="bar" min="100000" max="100000000"/>
    <Float64 name="tfl.E" valueReference="90" description="Controller's nominal value: Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact" start="700000000" unit="Pa" displayUnit="bar" min="10000000" max="10000000000"/>
    <Float64 name="tfl.rho" valueReference="91" description="Controller's nominal value: Oil density" causality="parameter" variability="fixed" initial="exact" start="870" unit="kg/m3" min="500" max="1500"/>
    <Float64 name="tfl.V_0A" valueReference="92" description="Controller's nominal value: Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="tfl.V_0B" valueReference="93" description="Controller's nominal value: Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="tfl.C_d" valueReference="94" description="Controller's nominal value: Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact" start="0.61" unit="1" min="0.1" max="1"/>
    <Float64 name="tfl.w" valueReference="95" description="Controller's nominal value: Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact" start="0.0305" unit="m" displayUnit="mm" min="0.0001" max="1"/>
    <Float64 name="tfl.k_0" valueReference="96" description="Controller's nominal value: Static spool gain" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m/V" min="1e-7" max="0.1"/>
    <Float64 name="tfl.u_max" valueReference="97" description="Controller's nominal value: Valve command saturation" causality="parameter" variability="fixed" initial="exact" start="10" unit="V" min="0.1" max="100"/>
    <Float64 name="tfl.C_ip" valueReference="98" description="Controller's nominal value: Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact" start="2e-13" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="tfl.C_ep" valueReference="99" description="Controller's nominal value: External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact" start="0" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="tfl.k_q" valueReference="100" description="Nominal valve flow gain of eqs (21)-(23); default: the nominal valve's extending gain at p_L = 0, k_0 C_d w sqrt(2 p_s/(rho (1+n^3))); change it with C_d, w, k_0, p_s, or on purpose to mis-tune" causality="parameter" variability="tunable" initial="exact" start="0.00022842438719948284" unit="m3/(s.V)" min="0"/>
    <Float64 name="tfl.rate_filter_corner" valueReference="101" description="Corner of the first-order low-pass on the differences of measured lengths and pressures" causality="parameter" variability="tunable" initial="exact" start="200" unit="Hz" min="0"/>
    <Float64 name="tfl.F_c" valueReference="102" description="Nominal Coulomb friction" causality="parameter" variability="fixed" initial="exact" start="150" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="tfl.F_s" valueReference="103" description="Nominal static friction" causality="parameter" variability="fixed" initial="exact" start="250" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="tfl.v_s" valueReference="104" description="Nominal Stribeck velocity" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="m/s" displayUnit="mm/s" min="1e-5" max="10"/>
    <Float64 name="tfl.v_eps" valueReference="105" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m/s" displayUnit="mm/s" min="1e-6" max="1"/>
    <Float64 name="tfl.b" valueReference="106" description="Nominal viscous friction" causality="parameter" variability="fixed" initial="exact" start="800" unit="N.s/m" min="0" max="1000000"/>
    <Float64 name="tfl.m_p" valueReference="107" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact" start="137" unit="kg" min="0.001" max="1000000"/>
    <Float64 name="tfl.I_p" valueReference="108" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact" start="12 12 21" unit="kg.m2" min="1e-6" max="1000000">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tfl.m_a" valueReference="111" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact" start="15" unit="kg" min="0" max="100000"/>
    <Float64 name="tfl.e_a" valueReference="112" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="tfl.I_a" valueReference="113" description="Rod inertia" causality="parameter" variability="fixed" initial="exact" start="0.004 1.3" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="tfl.m_b" valueReference="115" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact" start="30" unit="kg" min="0" max="100000"/>
    <Float64 name="tfl.e_b" valueReference="116" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="tfl.I_b" valueReference="117" description="Cylinder inertia" causality="parameter" variability="fixed" initial="exact" start="0.05 2.5" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="tfl.g" valueReference="119" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact" start="9.81" unit="m/s2" min="0" max="100"/>
    <Float64 name="tfl.K_p" valueReference="120" description="Pose error gain of eq (19)" causality="parameter" variability="tunable" initial="exact" start="14400" unit="1/s2" min="0"/>
    <Float64 name="tfl.K_d" valueReference="121" description="Pose error-rate gain of eq (19)" causality="parameter" variability="tunable" initial="exact" start="180" unit="1/s" min="0"/>
    <Float64 name="tfl.K_f" valueReference="122" description="Pressure-loop gain" causality="parameter" variability="tunable" initial="exact" start="200" unit="1/s" min="0"/>
    <Int32 name="stewartplatform.actuation" valueReference="123" description="0: hydraulic (valves drive the legs); 1: force_cmd drives the mechanics directly, bypassing hydraulics and friction" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Float64 name="stewartplatform.R_u" valueReference="124" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact" start="0.56" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stewartplatform.R_d" valueReference="125" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact" start="1.2" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stewartplatform.alpha_u" valueReference="126" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="stewartplatform.alpha_d" valueReference="127" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="stewartplatform.z_a" valueReference="128" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="stewartplatform.l0" valueReference="129" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact" start="1.83" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stewartplatform.stroke" valueReference="130" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact" start="0.74" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stewartplatform.m_p" valueReference="131" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact" start="137" unit="kg" min="0.001" max="1000000"/>
    <Float64 name="stewartplatform.I_p" valueReference="132" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact" start="12 12 21" unit="kg.m2" min="1e-6" max="1000000">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="stewartplatform.m_a" valueReference="135" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact" start="15" unit="kg" min="0" max="100000"/>
    <Float64 name="stewartplatform.e_a" valueReference="136" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="stewartplatform.I_a" valueReference="137" description="Rod inertia" causality="parameter" variability="fixed" initial="exact" start="0.004 1.3" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="stewartplatform.m_b" valueReference="139" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact" start="30" unit="kg" min="0" max="100000"/>
    <Float64 name="stewartplatform.e_b" valueReference="140" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="m" displayUnit="mm" min="0" max="100"/>
    <Float64 name="stewartplatform.I_b" valueReference="141" description="Cylinder inertia" causality="parameter" variability="fixed" initial="exact" start="0.05 2.5" unit="kg.m2" min="0" max="100000">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="stewartplatform.g" valueReference="143" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact" start="9.81" unit="m/s2" min="0" max="100"/>
    <Float64 name="stewartplatform.A1" valueReference="144" description="Cap-side piston area" causality="parameter" variability="fixed" initial="exact" start="0.0031" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="stewartplatform.A2" valueReference="145" description="Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact" start="0.0015" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="stewartplatform.p_s" valueReference="146" description="Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="7300000" unit="Pa" displayUnit="bar" min="100000" max="100000000"/>
    <Float64 name="stewartplatform.p_t" valueReference="147" description="Tank pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="0" unit="Pa" displayUnit="bar" min="-100000" max="10000000"/>
    <Float64 name="stewartplatform.E" valueReference="148" description="Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact" start="700000000" unit="Pa" displayUnit="bar" min="10000000" max="10000000000"/>
    <Float64 name="stewartplatform.rho" valueReference="149" description="Oil density" causality="parameter" variability="fixed" initial="exact" start="870" unit="kg/m3" min="500" max="1500"/>
    <Float64 name="stewartplatform.V_0A" valueReference="150" description="Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="stewartplatform.V_0B" valueReference="151" description="Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="stewartplatform.C_d" valueReference="152" description="Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact" start="0.61" unit="1" min="0.1" max="1"/>
    <Float64 name="stewartplatform.w" valueReference="153" description="Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact" start="0.0305" unit="m" displayUnit="mm" min="0.0001" max="1"/>
    <Float64 name="stewartplatform.xv_max" valueReference="154" description="Spool travel to its limit" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m" displayUnit="mm" min="1e-5" max="0.1"/>
    <Float64 name="stewartplatform.k_0" valueReference="155" description="Static spool gain" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m/V" min="1e-7" max="0.1"/>
    <Float64 name="stewartplatform.u_max" valueReference="156" description="Valve command saturation" causality="parameter" variability="fixed" initial="exact" start="10" unit="V" min="0.1" max="100"/>
    <Float64 name="stewartplatform.omega_v" valueReference="157" description="Spool natural frequency" causality="parameter" variability="fixed" initial="exact" start="502.6548245743669" unit="rad/s" displayUnit="deg/s" min="1" max="100000"/>
    <Float64 name="stewartplatform.zeta_v" valueReference="158" description="Spool damping ratio" causality="parameter" variability="fixed" initial="exact" start="0.7" unit="1" min="0.01" max="10"/>
    <Float64 name="stewartplatform.C_ip" valueReference="159" description="Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact" start="2e-13" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="stewartplatform.C_ep" valueReference="160" description="External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact" start="0" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="stewartplatform.F_c" valueReference="161" description="Coulomb friction" causality="parameter" variability="fixed" initial="exact" start="150" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="stewartplatform.F_s" valueReference="162" description="Static (breakaway) friction" causality="parameter" variability="fixed" initial="exact" start="250" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="stewartplatform.v_s" valueReference="163" description="Stribeck velocity" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="m/s" displayUnit="mm/s" min="1e-5" max="10"/>
    <Float64 name="stewartplatform.v_eps" valueReference="164" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m/s" displayUnit="mm/s" min="1e-6" max="1"/>
    <Float64 name="stewartplatform.b" valueReference="165" description="Viscous friction" causality="parameter" variability="fixed" initial="exact" start="800" unit="N.s/m" min="0" max="1000000"/>
    <Float64 name="stewartplatform.p_transition" valueReference="166" description="Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)" causality="parameter" variability="fixed" initial="exact" start="100000" unit="Pa" displayUnit="bar" min="100" max="1000000"/>
    <Float64 name="stewartplatform.p_cav" valueReference="167" description="Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)" causality="parameter" variability="fixed" initial="exact" start="-100000" unit="Pa" displayUnit="bar" min="-101325" max="0"/>
    <Float64 name="stewartplatform.cavitation_band" valueReference="168" description="Band above p_cav in which the bulk modulus falls from E to 0 (proposed)" causality="parameter" variability="fixed" initial="exact" start="200000" unit="Pa" displayUnit="bar" min="1000" max="1000000"/>
    <Float64 name="stewartplatform.relief_margin" valueReference="169" description="Port relief valves crack at p_s + relief_margin (proposed)" causality="parameter" variability="fixed" initial="exact" start="500000" unit="Pa" displayUnit="bar" min="0" max="10000000"/>
    <Float64 name="stewartplatform.relief_gain" valueReference="170" description="Relief flow per pressure above cracking; 0 disables (proposed)" causality="parameter" variability="fixed" initial="exact" start="1.67e-9" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="stewartplatform.k_stop" valueReference="171" description="End-stop cushion stiffness outside [0, stroke] (proposed)" causality="parameter" variability="fixed" initial="exact" start="100000000" unit="N/m" min="100000" max="10000000000"/>
    <Float64 name="stewartplatform.c_stop" valueReference="172" description="End-stop cushion damping (proposed)" causality="parameter" variability="fixed" initial="exact" start="200000" unit="N.s/m" min="0" max="100000000"/>
    <Float64 name="stewartplatform.stop_damping_depth" valueReference="173" description="Penetration over which the cushion damping fades in (proposed)" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m" displayUnit="mm" min="1e-6" max="0.01"/>
    <Float64 name="stewartplatform.omega_spool_stop" valueReference="174" description="Natural frequency of the spool's limit spring beyond xv_max (proposed)" causality="parameter" variability="fixed" initial="exact" start="5026.548245743669" unit="rad/s" displayUnit="deg/s" min="1" max="1000000"/>
    <Float64 name="stewartplatform.pose_start[1]" valueReference="175" description="Initial pose (at rest, statically held), x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="stewartplatform.pose_start[2]" valueReference="176" description="Initial pose (at rest, statically held), y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="stewartplatform.pose_start[3]" valueReference="177" description="Initial pose (at rest, statically held), z" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="stewartplatform.pose_start[4]" valueReference="178" description="Initial pose (at rest, statically held), roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="stewartplatform.pose_start[5]" valueReference="179" description="Initial pose (at rest, statically held), pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="stewartplatform.pose_start[6]" valueReference="180" description="Initial pose (at rest, statically held), yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="stewartplatform.sigma_length" valueReference="181" description="Standard deviation of the length sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0" max="0.01"/>
    <Float64 name="stewartplatform.sigma_pressure" valueReference="182" description="Standard deviation of the pressure sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact" start="0" unit="Pa" displayUnit="bar" min="0" max="1000000"/>
    <Int32 name="stewartplatform.noise_seed" valueReference="183" description="Seed of the sensor noise: same seed, same noise" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="2147483647"/>
    <Float64 name="stewartplatform.tolerance" valueReference="184" description="Integrator local error tolerance, relative to 1 m, 1 m/s, xv_max, p_s (1e-6 meets 1 µm / 0.1 % on the roll test with margins ≈ 17× / 16×)" causality="parameter" variability="fixed" initial="exact" start="1e-6" unit="1" min="1e-12" max="0.01"/>
    <Float64 name="stewartplatform.macro_step" valueReference="185" description="Longest interval over which the 13-body mass matrix, Coriolis and gravity terms are held (hydraulic mode)" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="s" displayUnit="ms" min="1e-5" max="0.01"/>
    <Int32 name="stewartplatform.max_rhs_per_ms" valueReference="186" description="Work budget of fmi3DoStep: right-hand-side evaluations per ms of communication step (the project's scenarios need 4-20, the valves slammed into the end stops 5.7); past it the step is discarded with a message naming what limited it" causality="parameter" variability="fixed" initial="exact" start="10000" min="100" max="2147483647"/>
    <Int32 name="stewartplatform.integrator" valueReference="187" description="0: adaptive (error-controlled, fastest on average, cost varies with the motion); 1: fixed, the real-time mode (ROS34PW2 at fixed steps h_fixed, no rejection: 4 right-hand sides per step whatever the motion; tolerance and max_rhs_per_ms then do not apply; accuracy in docs/PERFORMANCE.md)" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Float64 name="stewartplatform.h_fixed" valueReference="188" description="Step of the real-time mode (integrator = 1), default 0.5 ms (8 right-hand sides per ms); each macro_step is split into ceil(macro_step / h_fixed) equal steps, so steps longer than macro_step or the communication step are shortened to them" causality="parameter" variability="fixed" initial="exact" start="0.0005" unit="s" displayUnit="ms" min="1e-5" max="0.01"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="1" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="2" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="3" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="4" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="5" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="6" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="12" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="18" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="24" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="30" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="31" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="32" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="33" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="34" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="35" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="36" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="42" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
    <InitialUnknown valueReference="48" dependencies="54 55 56 57 58 59 60 61 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 111 112 113 115 116 117 119 120 121 122 123 124 125 126 127 128 129 130 131 132 135 136 137 139 140 141 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188"/>
  </ModelStructure>
</fmiModelDescription>
