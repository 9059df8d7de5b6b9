<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PDFC" instantiationToken="{8217055d-e912-57d3-a711-4ce4cd787197}" description="PD controller with friction compensation (the paper's baseline), joint space, sampled" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 3.0 layer)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PDFC" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Unit name="1">
      <BaseUnit/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, rejected values, failed steps (always logged)"/>
    <Category name="logStatusWarning" description="Warnings from the model, e.g. a leg reaching an end stop (always logged)"/>
    <Category name="logEvents" description="Model events: initialization summary and similar notices"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="84" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pose_ref[1]" valueReference="0" description="Reference pose, surge x" causality="input" variability="continuous" start="0" unit="m" displayUnit="mm" min="-100" max="100"/>
    <Float64 name="pose_ref[2]" valueReference="1" description="Reference pose, sway y" causality="input" variability="continuous" start="0" unit="m" displayUnit="mm" min="-100" max="100"/>
    <Float64 name="pose_ref[3]" valueReference="2" description="Reference pose, heave z" causality="input" variability="continuous" start="0" unit="m" displayUnit="mm" min="-100" max="100"/>
    <Float64 name="pose_ref[4]" valueReference="3" description="Reference pose, roll" causality="input" variability="continuous" start="0" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="pose_ref[5]" valueReference="4" description="Reference pose, pitch" causality="input" variability="continuous" start="0" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="pose_ref[6]" valueReference="5" description="Reference pose, yaw" causality="input" variability="continuous" start="0" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="pose_ref_dot[1]" valueReference="6" description="Reference pose rate, surge x" causality="input" variability="continuous" start="0" unit="m/s" displayUnit="mm/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_dot[2]" valueReference="7" description="Reference pose rate, sway y" causality="input" variability="continuous" start="0" unit="m/s" displayUnit="mm/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_dot[3]" valueReference="8" description="Reference pose rate, heave z" causality="input" variability="continuous" start="0" unit="m/s" displayUnit="mm/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_dot[4]" valueReference="9" description="Reference pose rate, roll" causality="input" variability="continuous" start="0" unit="rad/s" displayUnit="deg/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_dot[5]" valueReference="10" description="Reference pose rate, pitch" causality="input" variability="continuous" start="0" unit="rad/s" displayUnit="deg/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_dot[6]" valueReference="11" description="Reference pose rate, yaw" causality="input" variability="continuous" start="0" unit="rad/s" displayUnit="deg/s" min="-1000" max="1000"/>
    <Float64 name="pose_ref_ddot[1]" valueReference="12" description="Reference pose acceleration, surge x" causality="input" variability="continuous" start="0" unit="m/s2" min="-1000000" max="1000000"/>
    <Float64 name="pose_ref_ddot[2]" valueReference="13" description="Reference pose acceleration, sway y" causality="input" variability="continuous" start="0" unit="m/s2" min="-1000000" max="1000000"/>
    <Float64 name="pose_ref_ddot[3]" valueReference="14" description="Reference pose acceleration, heave z" causality="input" variability="continuous" start="0" unit="m/s2" min="-1000000" max="1000000"/>
    <Float64 name="pose_ref_ddot[4]" valueReference="15" description="Reference pose acceleration, roll" causality="input" variability="continuous" start="0" unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000"/>
    <Float64 name="pose_ref_ddot[5]" valueReference="16" description="Reference pose acceleration, pitch" causality="input" variability="continuous" start="0" unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000"/>
    <Float64 name="pose_ref_ddot[6]" valueReference="17" description="Reference pose acceleration, yaw" causality="input" variability="continuous" start="0" unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000"/>
    <Float64 name="length" valueReference="18" description="Measured length of leg 1" causality="input" variability="continuous" start="1.83 1.83 1.83 1.83 1.83 1.83" unit="m" displayUnit="mm" min="0" max="150">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pA" valueReference="24" description="Measured cap-side pressure of leg 1" causality="input" variability="continuous" start="268148.5149142345 268148.5149142342 268148.5149142343 268148.5149142341 268148.5149142345 268148.51491423417" unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="pB" valueReference="30" description="Measured rod-side pressure of leg 1" causality="input" variability="continuous" start="268148.5149142345 268148.5149142342 268148.5149142343 268148.5149142341 268148.5149142345 268148.51491423417" unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="u" valueReference="36" description="Valve command of leg 1" causality="output" variability="discrete" initial="calculated" unit="V" min="-100" max="100">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="length_ref" valueReference="42" description="Desired length of leg 1 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="e" valueReference="48" description="Leg error l_d - l of leg 1" causality="output" variability="discrete" initial="calculated" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="R_u" valueReference="54" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact" start="0.56" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="R_d" valueReference="55" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact" start="1.2" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="alpha_u" valueReference="56" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="alpha_d" valueReference="57" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact" start="0.17453292519943295" unit="rad" displayUnit="deg" min="0" max="1.0471975511965979"/>
    <Float64 name="z_a" valueReference="58" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="-10" max="10"/>
    <Float64 name="l0" valueReference="59" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact" start="1.83" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="stroke" valueReference="60" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact" start="0.74" unit="m" displayUnit="mm" min="0.001" max="100"/>
    <Float64 name="A1" valueReference="61" description="Controller's nominal value: Cap-side piston area" causality="parameter" variability="fixed" initial="exact" start="0.0031" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="A2" valueReference="62" description="Controller's nominal value: Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact" start="0.0015" unit="m2" displayUnit="cm2" min="1e-6" max="1"/>
    <Float64 name="p_s" valueReference="63" description="Controller's nominal value: Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact" start="7300000" unit="Pa" displayUnit="bar" min="100000" max="100000000"/>
    <Float64 name="E" valueReference="64" description="Controller's nominal value: Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact" start="700000000" unit="Pa" displayUnit="bar" min="10000000" max="10000000000"/>
    <Float64 name="rho" valueReference="65" description="Controller's nominal value: Oil density" causality="parameter" variability="fixed" initial="exact" start="870" unit="kg/m3" min="500" max="1500"/>
    <Float64 name="V_0A" valueReference="66" description="Controller's nominal value: Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="V_0B" valueReference="67" description="Controller's nominal value: Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m3" displayUnit="L" min="1e-7" max="1"/>
    <Float64 name="C_d" valueReference="68" description="Controller's nominal value: Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact" start="0.61" unit="1" min="0.1" max="1"/>
    <Float64 name="w" valueReference="69" description="Controller's nominal value: Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact" start="0.0305" unit="m" displayUnit="mm" min="0.0001" max="1"/>
    <Float64 name="k_0" valueReference="70" description="Controller's nominal value: Static spool gain" causality="parameter" variability="fixed" initial="exact" start="0.0001" unit="m/V" min="1e-7" max="0.1"/>
    <Float64 name="u_max" valueReference="71" description="Controller's nominal value: Valve command saturation" causality="parameter" variability="fixed" initial="exact" start="10" unit="V" min="0.1" max="100"/>
    <Float64 name="C_ip" valueReference="72" description="Controller's nominal value: Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact" start="2e-13" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="C_ep" valueReference="73" description="Controller's nominal value: External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact" start="0" unit="m3/(s.Pa)" min="0" max="1e-6"/>
    <Float64 name="k_q" valueReference="74" description="Nominal valve flow gain of eqs (21)-(23); default: the nominal valve's extending gain at p_L = 0, k_0 C_d w sqrt(2 p_s/(rho (1+n^3))); change it with C_d, w, k_0, p_s, or on purpose to mis-tune" causality="parameter" variability="tunable" initial="exact" start="0.00022842438719948284" unit="m3/(s.V)" min="0"/>
    <Float64 name="rate_filter_corner" valueReference="75" description="Corner of the first-order low-pass on the differences of measured lengths and pressures" causality="parameter" variability="tunable" initial="exact" start="100" unit="Hz" min="0"/>
    <Float64 name="F_c" valueReference="76" description="Nominal Coulomb friction" causality="parameter" variability="fixed" initial="exact" start="150" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="F_s" valueReference="77" description="Nominal static friction" causality="parameter" variability="fixed" initial="exact" start="250" unit="N" displayUnit="kN" min="0" max="100000"/>
    <Float64 name="v_s" valueReference="78" description="Nominal Stribeck velocity" causality="parameter" variability="fixed" initial="exact" start="0.01" unit="m/s" displayUnit="mm/s" min="1e-5" max="10"/>
    <Float64 name="v_eps" valueReference="79" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact" start="0.001" unit="m/s" displayUnit="mm/s" min="1e-6" max="1"/>
    <Float64 name="b" valueReference="80" description="Nominal viscous friction" causality="parameter" variability="fixed" initial="exact" start="800" unit="N.s/m" min="0" max="1000000"/>
    <Float64 name="K_p" valueReference="81" description="Proportional gain on the leg error" causality="parameter" variability="tunable" initial="exact" start="20" unit="1/s" min="0"/>
    <Float64 name="K_d" valueReference="82" description="Derivative gain on the leg error rate" causality="parameter" variability="tunable" initial="exact" start="0" unit="1" min="0"/>
    <Float64 name="velocity_feedforward" valueReference="83" description="Weight of the desired leg rate fed forward (0: none)" causality="parameter" variability="tunable" initial="exact" start="0" unit="1" min="0" max="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 18 24 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="42" dependencies="0 1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="0 1 2 3 4 5 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 18 24 30 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 18 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
  <Annotations>
    <Annotation type="org.stewart-cosim.tuning">
      <SearchSpace>
        <Gain variable="K_p" min="5" max="40" scale="log"/>
        <Gain variable="K_d" min="0" max="0.2" scale="linear"/>
      </SearchSpace>
    </Annotation>
  </Annotations>
</fmiModelDescription>
