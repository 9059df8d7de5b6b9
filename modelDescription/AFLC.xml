<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AFLC" guid="{bac514fa-7530-5769-b975-0bc9845b7cc4}" description="Approximate feedback linearization controller (the paper's), joint space, sampled" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 2.0 CS layer)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AFLC" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/(s.Pa)">
      <BaseUnit kg="-1" m="2" s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, rejected values, failed steps (always logged)"/>
    <Category name="logStatusWarning" description="Warnings from the model, e.g. a leg reaching an end stop (always logged)"/>
    <Category name="logEvents" description="Model events: initialization summary and similar notices"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.001"/>
  <VendorAnnotations>
    <Tool name="org.stewart-cosim.tuning">
      <SearchSpace>
        <Gain variable="K_p1" min="5" max="80" scale="log"/>
        <Gain variable="h_filter" min="5" max="80" scale="log"/>
        <Gain variable="K_pf" min="2e-8" max="5e-7" scale="log"/>
        <Gain variable="damping_filter" min="1" max="30" scale="log"/>
      </SearchSpace>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="pose_ref[1]" valueReference="0" description="Reference pose, surge x" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[2]" valueReference="1" description="Reference pose, sway y" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[3]" valueReference="2" description="Reference pose, heave z" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[4]" valueReference="3" description="Reference pose, roll" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[5]" valueReference="4" description="Reference pose, pitch" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[6]" valueReference="5" description="Reference pose, yaw" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[1]" valueReference="6" description="Reference pose rate, surge x" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[2]" valueReference="7" description="Reference pose rate, sway y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[3]" valueReference="8" description="Reference pose rate, heave z" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[4]" valueReference="9" description="Reference pose rate, roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[5]" valueReference="10" description="Reference pose rate, pitch" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_dot[6]" valueReference="11" description="Reference pose rate, yaw" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[1]" valueReference="12" description="Reference pose acceleration, surge x" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[2]" valueReference="13" description="Reference pose acceleration, sway y" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[3]" valueReference="14" description="Reference pose acceleration, heave z" causality="input" variability="continuous">
      <Real unit="m/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[4]" valueReference="15" description="Reference pose acceleration, roll" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[5]" valueReference="16" description="Reference pose acceleration, pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref_ddot[6]" valueReference="17" description="Reference pose acceleration, yaw" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="length[1]" valueReference="18" description="Measured length of leg 1" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="length[2]" valueReference="19" description="Measured length of leg 2" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="length[3]" valueReference="20" description="Measured length of leg 3" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="length[4]" valueReference="21" description="Measured length of leg 4" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="length[5]" valueReference="22" description="Measured length of leg 5" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="length[6]" valueReference="23" description="Measured length of leg 6" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="0" max="150" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="pA[1]" valueReference="24" description="Measured cap-side pressure of leg 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142345"/>
    </ScalarVariable>
    <ScalarVariable name="pA[2]" valueReference="25" description="Measured cap-side pressure of leg 2" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142342"/>
    </ScalarVariable>
    <ScalarVariable name="pA[3]" valueReference="26" description="Measured cap-side pressure of leg 3" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142343"/>
    </ScalarVariable>
    <ScalarVariable name="pA[4]" valueReference="27" description="Measured cap-side pressure of leg 4" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142341"/>
    </ScalarVariable>
    <ScalarVariable name="pA[5]" valueReference="28" description="Measured cap-side pressure of leg 5" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142345"/>
    </ScalarVariable>
    <ScalarVariable name="pA[6]" valueReference="29" description="Measured cap-side pressure of leg 6" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.51491423417"/>
    </ScalarVariable>
    <ScalarVariable name="pB[1]" valueReference="30" description="Measured rod-side pressure of leg 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142345"/>
    </ScalarVariable>
    <ScalarVariable name="pB[2]" valueReference="31" description="Measured rod-side pressure of leg 2" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142342"/>
    </ScalarVariable>
    <ScalarVariable name="pB[3]" valueReference="32" description="Measured rod-side pressure of leg 3" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142343"/>
    </ScalarVariable>
    <ScalarVariable name="pB[4]" valueReference="33" description="Measured rod-side pressure of leg 4" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142341"/>
    </ScalarVariable>
    <ScalarVariable name="pB[5]" valueReference="34" description="Measured rod-side pressure of leg 5" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.5149142345"/>
    </ScalarVariable>
    <ScalarVariable name="pB[6]" valueReference="35" description="Measured rod-side pressure of leg 6" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-1000000000" max="1000000000" start="268148.51491423417"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="36" description="Valve command of leg 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="37" description="Valve command of leg 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="38" description="Valve command of leg 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="39" description="Valve command of leg 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="40" description="Valve command of leg 5" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="41" description="Valve command of leg 6" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[1]" valueReference="42" description="Desired length of leg 1 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[2]" valueReference="43" description="Desired length of leg 2 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[3]" valueReference="44" description="Desired length of leg 3 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[4]" valueReference="45" description="Desired length of leg 4 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[5]" valueReference="46" description="Desired length of leg 5 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[6]" valueReference="47" description="Desired length of leg 6 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="48" description="Leg error l_d - l of leg 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="49" description="Leg error l_d - l of leg 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="50" description="Leg error l_d - l of leg 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[4]" valueReference="51" description="Leg error l_d - l of leg 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[5]" valueReference="52" description="Leg error l_d - l of leg 5" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="e[6]" valueReference="53" description="Leg error l_d - l of leg 6" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="R_u" valueReference="54" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="R_d" valueReference="55" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_u" valueReference="56" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_d" valueReference="57" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="z_a" valueReference="58" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="l0" valueReference="59" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="60" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.74"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="61" description="Controller's nominal value: Cap-side piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="62" description="Controller's nominal value: Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="63" description="Controller's nominal value: Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="100000000" start="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="64" description="Controller's nominal value: Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000000" max="10000000000" start="700000000"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="65" description="Controller's nominal value: Oil density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="500" max="1500" start="870"/>
    </ScalarVariable>
    <ScalarVariable name="V_0A" valueReference="66" description="Controller's nominal value: Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="V_0B" valueReference="67" description="Controller's nominal value: Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="C_d" valueReference="68" description="Controller's nominal value: Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1" start="0.61"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="69" description="Controller's nominal value: Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.0305"/>
    </ScalarVariable>
    <ScalarVariable name="k_0" valueReference="70" description="Controller's nominal value: Static spool gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/V" min="1e-7" max="0.1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="71" description="Controller's nominal value: Valve command saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="C_ip" valueReference="72" description="Controller's nominal value: Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="2e-13"/>
    </ScalarVariable>
    <ScalarVariable name="C_ep" valueReference="73" description="Controller's nominal value: External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_q" valueReference="74" description="Nominal valve flow gain of eqs (21)-(23); default: the nominal valve's extending gain at p_L = 0, k_0 C_d w sqrt(2 p_s/(rho (1+n^3))); change it with C_d, w, k_0, p_s, or on purpose to mis-tune" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m3/(s.V)" min="0" start="0.00022842438719948284"/>
    </ScalarVariable>
    <ScalarVariable name="rate_filter_corner" valueReference="75" description="Corner of the first-order low-pass on the differences of measured lengths and pressures" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="h[1]" valueReference="76" description="h = k H(t - dt) of leg 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="h[2]" valueReference="77" description="h = k H(t - dt) of leg 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="h[3]" valueReference="78" description="h = k H(t - dt) of leg 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="h[4]" valueReference="79" description="h = k H(t - dt) of leg 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="h[5]" valueReference="80" description="h = k H(t - dt) of leg 5" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="h[6]" valueReference="81" description="h = k H(t - dt) of leg 6" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="k[1]" valueReference="82" description="Switch factor k of leg 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="k[2]" valueReference="83" description="Switch factor k of leg 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="k[3]" valueReference="84" description="Switch factor k of leg 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="k[4]" valueReference="85" description="Switch factor k of leg 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="k[5]" valueReference="86" description="Switch factor k of leg 5" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="k[6]" valueReference="87" description="Switch factor k of leg 6" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="K_p1" valueReference="88" description="Leg error gain K_p1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="e_max" valueReference="89" description="Error scale of the continuous switch (29)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="e_dot_max" valueReference="90" description="Error-rate scale of the continuous switch (29)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="eps" valueReference="91" description="Error threshold of the hard switch (28)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="eps_dot" valueReference="92" description="Error-rate threshold of the hard switch (28)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="h_filter" valueReference="93" description="Corner of the low-pass on the estimate H(t - dt); 0 = none (the paper's exact form)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="K_pf" valueReference="94" description="Active damping: -K_pf (p_L - lowpass(p_L)) in the bracket of eq (23); 0 = off (the paper's law)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/(s.Pa)" min="0" start="1e-7"/>
    </ScalarVariable>
    <ScalarVariable name="damping_filter" valueReference="95" description="Corner of the low-pass whose output the damping term subtracts from p_L" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="switch" valueReference="96" description="0: continuous switch (29), 1: hard switch (28)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="H_form" valueReference="97" description="0: H from pressures, eq (25); 1: time-delay estimation from the last command and rate" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19 25 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 26 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21 27 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22 28 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23 29 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24 30 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19 25 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 26 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21 27 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22 28 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23 29 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24 30 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19 25 31 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 26 32 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21 27 33 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22 28 34 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23 29 35 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24 30 36 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 19 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 20 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 21 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 22 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 23 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 24 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19 25 31 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 26 32 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21 27 33 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22 28 34 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23 29 35 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24 30 36 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 19 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 21 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 22 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 23 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 24 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
