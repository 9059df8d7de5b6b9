<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="StewartPlatform" guid="{5769a1d1-7a59-5132-af6c-57317f7241f9}" description="Hydraulic 6-DOF Stewart platform: 13-body mechanics and six valve-controlled unsymmetrical cylinders" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 2.0 CS layer)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="StewartPlatform" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="StewartPlatform" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="u[1]" valueReference="0" description="Servo-valve command, leg 1 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="1" description="Servo-valve command, leg 2 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="2" description="Servo-valve command, leg 3 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="3" description="Servo-valve command, leg 4 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="4" description="Servo-valve command, leg 5 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="5" description="Servo-valve command, leg 6 (saturates at ±u_max)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[1]" valueReference="6" description="Actuator force along leg 1, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[2]" valueReference="7" description="Actuator force along leg 2, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[3]" valueReference="8" description="Actuator force along leg 3, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[4]" valueReference="9" description="Actuator force along leg 4, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[5]" valueReference="10" description="Actuator force along leg 5, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_cmd[6]" valueReference="11" description="Actuator force along leg 6, used when actuation = 1" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-100000000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[1]" valueReference="12" description="External force x on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[2]" valueReference="13" description="External force y on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[3]" valueReference="14" description="External force z on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[4]" valueReference="15" description="External torque x on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000000000" max="100000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[5]" valueReference="16" description="External torque y on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000000000" max="100000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_ext[6]" valueReference="17" description="External torque z on the platform at its COM, in L" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000000000" max="100000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="length[1]" valueReference="18" description="Joint-to-joint leg length (LVDT sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[2]" valueReference="19" description="Joint-to-joint leg length (LVDT sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[3]" valueReference="20" description="Joint-to-joint leg length (LVDT sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[4]" valueReference="21" description="Joint-to-joint leg length (LVDT sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[5]" valueReference="22" description="Joint-to-joint leg length (LVDT sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[6]" valueReference="23" description="Joint-to-joint leg length (LVDT sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[1]" valueReference="24" description="Leg length rate, leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[2]" valueReference="25" description="Leg length rate, leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[3]" valueReference="26" description="Leg length rate, leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[4]" valueReference="27" description="Leg length rate, leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[5]" valueReference="28" description="Leg length rate, leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="length_dot[6]" valueReference="29" description="Leg length rate, leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="pA[1]" valueReference="30" description="Cap-side chamber pressure (sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[2]" valueReference="31" description="Cap-side chamber pressure (sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[3]" valueReference="32" description="Cap-side chamber pressure (sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[4]" valueReference="33" description="Cap-side chamber pressure (sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[5]" valueReference="34" description="Cap-side chamber pressure (sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[6]" valueReference="35" description="Cap-side chamber pressure (sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[1]" valueReference="36" description="Rod-side chamber pressure (sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[2]" valueReference="37" description="Rod-side chamber pressure (sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[3]" valueReference="38" description="Rod-side chamber pressure (sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[4]" valueReference="39" description="Rod-side chamber pressure (sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[5]" valueReference="40" description="Rod-side chamber pressure (sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[6]" valueReference="41" description="Rod-side chamber pressure (sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="force[1]" valueReference="42" description="Actuator force along the leg (positive pushes the platform away), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="force[2]" valueReference="43" description="Actuator force along the leg (positive pushes the platform away), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="force[3]" valueReference="44" description="Actuator force along the leg (positive pushes the platform away), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="force[4]" valueReference="45" description="Actuator force along the leg (positive pushes the platform away), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="force[5]" valueReference="46" description="Actuator force along the leg (positive pushes the platform away), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="force[6]" valueReference="47" description="Actuator force along the leg (positive pushes the platform away), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1]" valueReference="48" description="Spool position / xv_max, leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2]" valueReference="49" description="Spool position / xv_max, leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3]" valueReference="50" description="Spool position / xv_max, leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4]" valueReference="51" description="Spool position / xv_max, leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[5]" valueReference="52" description="Spool position / xv_max, leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[6]" valueReference="53" description="Spool position / xv_max, leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pose[1]" valueReference="54" description="True platform pose, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[2]" valueReference="55" description="True platform pose, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[3]" valueReference="56" description="True platform pose, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[4]" valueReference="57" description="True platform pose, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[5]" valueReference="58" description="True platform pose, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[6]" valueReference="59" description="True platform pose, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[1]" valueReference="60" description="True platform pose rate, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[2]" valueReference="61" description="True platform pose rate, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[3]" valueReference="62" description="True platform pose rate, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[4]" valueReference="63" description="True platform pose rate, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[5]" valueReference="64" description="True platform pose rate, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_dot[6]" valueReference="65" description="True platform pose rate, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="actuation" valueReference="66" description="0: hydraulic (valves drive the legs); 1: force_cmd drives the mechanics directly, bypassing hydraulics and friction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_u" valueReference="67" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="R_d" valueReference="68" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_u" valueReference="69" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_d" valueReference="70" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="z_a" valueReference="71" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="l0" valueReference="72" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="73" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.74"/>
    </ScalarVariable>
    <ScalarVariable name="m_p" valueReference="74" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000000" start="137"/>
    </ScalarVariable>
    <ScalarVariable name="I_p[1]" valueReference="75" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="I_p[2]" valueReference="76" description="Platform principal inertia about U y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="I_p[3]" valueReference="77" description="Platform principal inertia about U z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="21"/>
    </ScalarVariable>
    <ScalarVariable name="m_a" valueReference="78" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="e_a" valueReference="79" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="I_a[1]" valueReference="80" description="Rod inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="I_a[2]" valueReference="81" description="Rod inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="m_b" valueReference="82" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="e_b" valueReference="83" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="I_b[1]" valueReference="84" description="Cylinder inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="I_b[2]" valueReference="85" description="Cylinder inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="86" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="87" description="Cap-side piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="88" description="Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="89" description="Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="100000000" start="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="p_t" valueReference="90" description="Tank pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="10000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="91" description="Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000000" max="10000000000" start="700000000"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="92" description="Oil density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="500" max="1500" start="870"/>
    </ScalarVariable>
    <ScalarVariable name="V_0A" valueReference="93" description="Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="V_0B" valueReference="94" description="Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="C_d" valueReference="95" description="Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1" start="0.61"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="96" description="Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.0305"/>
    </ScalarVariable>
    <ScalarVariable name="xv_max" valueReference="97" description="Spool travel to its limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="k_0" valueReference="98" description="Static spool gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/V" min="1e-7" max="0.1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="99" description="Valve command saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="omega_v" valueReference="100" description="Spool natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="1" max="100000" start="502.6548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_v" valueReference="101" description="Spool damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="C_ip" valueReference="102" description="Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="2e-13"/>
    </ScalarVariable>
    <ScalarVariable name="C_ep" valueReference="103" description="External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_c" valueReference="104" description="Coulomb friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="F_s" valueReference="105" description="Static (breakaway) friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="106" description="Stribeck velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-5" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v_eps" valueReference="107" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="108" description="Viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="p_transition" valueReference="109" description="Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100" max="1000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p_cav" valueReference="110" description="Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-101325" max="0" start="-100000"/>
    </ScalarVariable>
    <ScalarVariable name="cavitation_band" valueReference="111" description="Band above p_cav in which the bulk modulus falls from E to 0 (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000" max="1000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="relief_margin" valueReference="112" description="Port relief valves crack at p_s + relief_margin (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="10000000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="relief_gain" valueReference="113" description="Relief flow per pressure above cracking; 0 disables (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="1.67e-9"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="114" description="End-stop cushion stiffness outside [0, stroke] (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="100000" max="10000000000" start="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="c_stop" valueReference="115" description="End-stop cushion damping (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="stop_damping_depth" valueReference="116" description="Penetration over which the cushion damping fades in (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="omega_spool_stop" valueReference="117" description="Natural frequency of the spool's limit spring beyond xv_max (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="1" max="1000000" start="5026.548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[1]" valueReference="118" description="Initial pose (at rest, statically held), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[2]" valueReference="119" description="Initial pose (at rest, statically held), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[3]" valueReference="120" description="Initial pose (at rest, statically held), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[4]" valueReference="121" description="Initial pose (at rest, statically held), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[5]" valueReference="122" description="Initial pose (at rest, statically held), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[6]" valueReference="123" description="Initial pose (at rest, statically held), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_length" valueReference="124" description="Standard deviation of the length sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_pressure" valueReference="125" description="Standard deviation of the pressure sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="126" description="Seed of the sensor noise: same seed, same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="127" description="Integrator local error tolerance, relative to 1 m, 1 m/s, xv_max, p_s (1e-6 meets 1 µm / 0.1 % on the roll test with margins ≈ 17× / 16×)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="macro_step" valueReference="128" description="Longest interval over which the 13-body mass matrix, Coriolis and gravity terms are held (hydraulic mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-5" max="0.01" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="max_rhs_per_ms" valueReference="129" description="Work budget of fmi2DoStep: right-hand-side evaluations per ms of communication step (the project's scenarios need 4-20, the valves slammed into the end stops 5.7); past it the step is discarded with a message naming what limited it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="100" max="2147483647" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="integrator" valueReference="130" description="0: adaptive (error-controlled, fastest on average, cost varies with the motion); 1: fixed, the real-time mode (ROS34PW2 at fixed steps h_fixed, no rejection: 4 right-hand sides per step whatever the motion; tolerance and max_rhs_per_ms then do not apply; accuracy in docs/PERFORMANCE.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_fixed" valueReference="131" description="Step of the real-time mode (integrator = 1), default 0.5 ms (8 right-hand sides per ms); each macro_step is split into ceil(macro_step / h_fixed) equal steps, so steps longer than macro_step or the communication step are shortened to them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-5" max="0.01" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="state.position[1]" valueReference="132" description="Continuous state: platform position x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.position[2]" valueReference="133" description="Continuous state: platform position y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.position[3]" valueReference="134" description="Continuous state: platform position z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quaternion[1]" valueReference="135" description="Continuous state: platform quaternion w (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quaternion[2]" valueReference="136" description="Continuous state: platform quaternion i (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quaternion[3]" valueReference="137" description="Continuous state: platform quaternion j (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.quaternion[4]" valueReference="138" description="Continuous state: platform quaternion k (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.velocity[1]" valueReference="139" description="Continuous state: platform velocity x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.velocity[2]" valueReference="140" description="Continuous state: platform velocity y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.velocity[3]" valueReference="141" description="Continuous state: platform velocity z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.omega[1]" valueReference="142" description="Continuous state: platform angular velocity x (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.omega[2]" valueReference="143" description="Continuous state: platform angular velocity y (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.omega[3]" valueReference="144" description="Continuous state: platform angular velocity z (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[1].x_v" valueReference="145" description="Continuous state: leg 1 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[1].v_v" valueReference="146" description="Continuous state: leg 1 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[1].pA" valueReference="147" description="Continuous state: leg 1 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[1].pB" valueReference="148" description="Continuous state: leg 1 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[2].x_v" valueReference="149" description="Continuous state: leg 2 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[2].v_v" valueReference="150" description="Continuous state: leg 2 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[2].pA" valueReference="151" description="Continuous state: leg 2 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[2].pB" valueReference="152" description="Continuous state: leg 2 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[3].x_v" valueReference="153" description="Continuous state: leg 3 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[3].v_v" valueReference="154" description="Continuous state: leg 3 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[3].pA" valueReference="155" description="Continuous state: leg 3 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[3].pB" valueReference="156" description="Continuous state: leg 3 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[4].x_v" valueReference="157" description="Continuous state: leg 4 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[4].v_v" valueReference="158" description="Continuous state: leg 4 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[4].pA" valueReference="159" description="Continuous state: leg 4 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[4].pB" valueReference="160" description="Continuous state: leg 4 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[5].x_v" valueReference="161" description="Continuous state: leg 5 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[5].v_v" valueReference="162" description="Continuous state: leg 5 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[5].pA" valueReference="163" description="Continuous state: leg 5 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[5].pB" valueReference="164" description="Continuous state: leg 5 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[6].x_v" valueReference="165" description="Continuous state: leg 6 spool position x_v (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[6].v_v" valueReference="166" description="Continuous state: leg 6 spool velocity (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.5026548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[6].pA" valueReference="167" description="Continuous state: leg 6 pressure pA (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="state.leg[6].pB" valueReference="168" description="Continuous state: leg 6 pressure pB (Model Exchange; in CS the state after the last step)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.position[1])" valueReference="169" description="Time derivative of platform position x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.position[2])" valueReference="170" description="Time derivative of platform position y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.position[3])" valueReference="171" description="Time derivative of platform position z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="135"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quaternion[1])" valueReference="172" description="Time derivative of platform quaternion w (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quaternion[2])" valueReference="173" description="Time derivative of platform quaternion i (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quaternion[3])" valueReference="174" description="Time derivative of platform quaternion j (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quaternion[4])" valueReference="175" description="Time derivative of platform quaternion k (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.velocity[1])" valueReference="176" description="Time derivative of platform velocity x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.velocity[2])" valueReference="177" description="Time derivative of platform velocity y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.velocity[3])" valueReference="178" description="Time derivative of platform velocity z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.omega[1])" valueReference="179" description="Time derivative of platform angular velocity x (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.omega[2])" valueReference="180" description="Time derivative of platform angular velocity y (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="144"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.omega[3])" valueReference="181" description="Time derivative of platform angular velocity z (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[1].x_v)" valueReference="182" description="Time derivative of leg 1 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="146"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[1].v_v)" valueReference="183" description="Time derivative of leg 1 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="147"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[1].pA)" valueReference="184" description="Time derivative of leg 1 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="148"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[1].pB)" valueReference="185" description="Time derivative of leg 1 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="149"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[2].x_v)" valueReference="186" description="Time derivative of leg 2 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="150"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[2].v_v)" valueReference="187" description="Time derivative of leg 2 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="151"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[2].pA)" valueReference="188" description="Time derivative of leg 2 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="152"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[2].pB)" valueReference="189" description="Time derivative of leg 2 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="153"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[3].x_v)" valueReference="190" description="Time derivative of leg 3 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="154"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[3].v_v)" valueReference="191" description="Time derivative of leg 3 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="155"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[3].pA)" valueReference="192" description="Time derivative of leg 3 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="156"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[3].pB)" valueReference="193" description="Time derivative of leg 3 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="157"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[4].x_v)" valueReference="194" description="Time derivative of leg 4 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="158"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[4].v_v)" valueReference="195" description="Time derivative of leg 4 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="159"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[4].pA)" valueReference="196" description="Time derivative of leg 4 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="160"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[4].pB)" valueReference="197" description="Time derivative of leg 4 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="161"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[5].x_v)" valueReference="198" description="Time derivative of leg 5 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="162"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[5].v_v)" valueReference="199" description="Time derivative of leg 5 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="163"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[5].pA)" valueReference="200" description="Time derivative of leg 5 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="164"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[5].pB)" valueReference="201" description="Time derivative of leg 5 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="165"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[6].x_v)" valueReference="202" description="Time derivative of leg 6 spool position x_v (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="166"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[6].v_v)" valueReference="203" description="Time derivative of leg 6 spool velocity (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="167"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[6].pA)" valueReference="204" description="Time derivative of leg 6 pressure pA (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="168"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.leg[6].pB)" valueReference="205" description="Time derivative of leg 6 pressure pB (in CS: the integrator's last stage)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="169"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="20" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="21" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="22" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="23" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="24" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="25" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="26" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="27" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="28" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="29" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="30" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="31" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="32" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="33" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="34" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="35" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="36" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="37" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="38" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="39" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="40" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="41" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="42" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="43" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="44" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="45" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="46" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="47" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="48" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="49" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="50" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="51" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="52" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="53" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="54" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="55" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="56" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="57" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="58" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="59" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="60" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="61" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="62" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="63" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="64" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="65" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="66" dependencies="133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
    </Outputs>
    <Derivatives>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="19" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="20" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="21" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="22" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="23" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="24" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="25" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="26" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="27" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="28" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="29" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="30" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="31" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="32" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="33" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="34" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="35" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="36" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="37" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="38" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="39" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="40" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="41" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="42" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="43" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="44" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="45" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="46" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="47" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="48" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="49" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="50" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="51" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="52" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="53" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="54" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="55" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="56" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="57" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="58" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="59" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="60" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="61" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="62" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="63" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="64" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="65" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="66" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="133" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="134" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="135" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="136" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="137" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="138" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="139" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="140" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="141" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="142" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="143" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="144" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="145" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="146" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="147" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="148" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="149" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="150" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="151" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="152" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="153" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="154" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="155" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="156" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="157" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="158" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="159" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="160" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="161" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="162" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="163" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="164" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="165" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="166" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="167" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="168" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="169" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
