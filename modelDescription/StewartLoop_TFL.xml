<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="StewartLoop_TFL" guid="{e8068e52-271b-51e4-9dfe-17b2347714db}" description="The closed loop Trajectory -&gt; TFL (traditional feedback linearization) -&gt; StewartPlatform as one Co-Simulation FMU, Gauss-Seidel at h_inner" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 2.0 CS layer)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="StewartLoop_TFL" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="pose[1]" valueReference="0" description="True platform pose, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[2]" valueReference="1" description="True platform pose, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[3]" valueReference="2" description="True platform pose, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose[4]" valueReference="3" description="True platform pose, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[5]" valueReference="4" description="True platform pose, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[6]" valueReference="5" description="True platform pose, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="length[1]" valueReference="6" description="Joint-to-joint leg length (LVDT sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[2]" valueReference="7" description="Joint-to-joint leg length (LVDT sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[3]" valueReference="8" description="Joint-to-joint leg length (LVDT sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[4]" valueReference="9" description="Joint-to-joint leg length (LVDT sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[5]" valueReference="10" description="Joint-to-joint leg length (LVDT sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length[6]" valueReference="11" description="Joint-to-joint leg length (LVDT sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pA[1]" valueReference="12" description="Cap-side chamber pressure (sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[2]" valueReference="13" description="Cap-side chamber pressure (sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[3]" valueReference="14" description="Cap-side chamber pressure (sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[4]" valueReference="15" description="Cap-side chamber pressure (sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[5]" valueReference="16" description="Cap-side chamber pressure (sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pA[6]" valueReference="17" description="Cap-side chamber pressure (sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[1]" valueReference="18" description="Rod-side chamber pressure (sensor value), leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[2]" valueReference="19" description="Rod-side chamber pressure (sensor value), leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[3]" valueReference="20" description="Rod-side chamber pressure (sensor value), leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[4]" valueReference="21" description="Rod-side chamber pressure (sensor value), leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[5]" valueReference="22" description="Rod-side chamber pressure (sensor value), leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="pB[6]" valueReference="23" description="Rod-side chamber pressure (sensor value), leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="u[1]" valueReference="24" description="Valve command of leg 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="25" description="Valve command of leg 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[3]" valueReference="26" description="Valve command of leg 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[4]" valueReference="27" description="Valve command of leg 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[5]" valueReference="28" description="Valve command of leg 5" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="u[6]" valueReference="29" description="Valve command of leg 6" causality="output" variability="discrete" initial="calculated">
      <Real unit="V" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[1]" valueReference="30" description="Reference pose, surge x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[2]" valueReference="31" description="Reference pose, sway y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[3]" valueReference="32" description="Reference pose, heave z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[4]" valueReference="33" description="Reference pose, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[5]" valueReference="34" description="Reference pose, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_ref[6]" valueReference="35" description="Reference pose, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1]" valueReference="36" description="Spool position / xv_max, leg 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2]" valueReference="37" description="Spool position / xv_max, leg 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3]" valueReference="38" description="Spool position / xv_max, leg 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4]" valueReference="39" description="Spool position / xv_max, leg 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[5]" valueReference="40" description="Spool position / xv_max, leg 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="spool[6]" valueReference="41" description="Spool position / xv_max, leg 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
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
    <ScalarVariable name="length_ref[1]" valueReference="48" description="Desired length of leg 1 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[2]" valueReference="49" description="Desired length of leg 2 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[3]" valueReference="50" description="Desired length of leg 3 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[4]" valueReference="51" description="Desired length of leg 4 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[5]" valueReference="52" description="Desired length of leg 5 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="length_ref[6]" valueReference="53" description="Desired length of leg 6 (inverse kinematics of the reference)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="h_inner" valueReference="54" description="Inner step: the controller's sample time and the plant's step; communication steps are whole multiples of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[1]" valueReference="55" description="Sinusoid amplitude, surge x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[2]" valueReference="56" description="Sinusoid amplitude, sway y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[3]" valueReference="57" description="Sinusoid amplitude, heave z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[4]" valueReference="58" description="Sinusoid amplitude, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[5]" valueReference="59" description="Sinusoid amplitude, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.amplitude[6]" valueReference="60" description="Sinusoid amplitude, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[1]" valueReference="61" description="Sinusoid frequency, surge x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[2]" valueReference="62" description="Sinusoid frequency, sway y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[3]" valueReference="63" description="Sinusoid frequency, heave z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[4]" valueReference="64" description="Sinusoid frequency, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[5]" valueReference="65" description="Sinusoid frequency, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.frequency[6]" valueReference="66" description="Sinusoid frequency, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[1]" valueReference="67" description="Sinusoid phase at t = 0, surge x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[2]" valueReference="68" description="Sinusoid phase at t = 0, sway y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[3]" valueReference="69" description="Sinusoid phase at t = 0, heave z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[4]" valueReference="70" description="Sinusoid phase at t = 0, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[5]" valueReference="71" description="Sinusoid phase at t = 0, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.phase[6]" valueReference="72" description="Sinusoid phase at t = 0, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[1]" valueReference="73" description="Constant offset, surge x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[2]" valueReference="74" description="Constant offset, sway y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[3]" valueReference="75" description="Constant offset, heave z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[4]" valueReference="76" description="Constant offset, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[5]" valueReference="77" description="Constant offset, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.offset[6]" valueReference="78" description="Constant offset, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.ramp_time" valueReference="79" description="Duration of the smooth fade-in of the amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.R_u" valueReference="80" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.R_d" valueReference="81" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.alpha_u" valueReference="82" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.alpha_d" valueReference="83" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.z_a" valueReference="84" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.l0" valueReference="85" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.stroke" valueReference="86" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.74"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.A1" valueReference="87" description="Controller's nominal value: Cap-side piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.A2" valueReference="88" description="Controller's nominal value: Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.p_s" valueReference="89" description="Controller's nominal value: Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="100000000" start="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.E" valueReference="90" description="Controller's nominal value: Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000000" max="10000000000" start="700000000"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.rho" valueReference="91" description="Controller's nominal value: Oil density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="500" max="1500" start="870"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.V_0A" valueReference="92" description="Controller's nominal value: Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.V_0B" valueReference="93" description="Controller's nominal value: Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.C_d" valueReference="94" description="Controller's nominal value: Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1" start="0.61"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.w" valueReference="95" description="Controller's nominal value: Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.0305"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.k_0" valueReference="96" description="Controller's nominal value: Static spool gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/V" min="1e-7" max="0.1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.u_max" valueReference="97" description="Controller's nominal value: Valve command saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.C_ip" valueReference="98" description="Controller's nominal value: Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="2e-13"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.C_ep" valueReference="99" description="Controller's nominal value: External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.k_q" valueReference="100" description="Nominal valve flow gain of eqs (21)-(23); default: the nominal valve's extending gain at p_L = 0, k_0 C_d w sqrt(2 p_s/(rho (1+n^3))); change it with C_d, w, k_0, p_s, or on purpose to mis-tune" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m3/(s.V)" min="0" start="0.00022842438719948284"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.rate_filter_corner" valueReference="101" description="Corner of the first-order low-pass on the differences of measured lengths and pressures" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.F_c" valueReference="102" description="Nominal Coulomb friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.F_s" valueReference="103" description="Nominal static friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.v_s" valueReference="104" description="Nominal Stribeck velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-5" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.v_eps" valueReference="105" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.b" valueReference="106" description="Nominal viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.m_p" valueReference="107" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000000" start="137"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_p[1]" valueReference="108" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_p[2]" valueReference="109" description="Platform principal inertia about U y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_p[3]" valueReference="110" description="Platform principal inertia about U z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="21"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.m_a" valueReference="111" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.e_a" valueReference="112" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_a[1]" valueReference="113" description="Rod inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_a[2]" valueReference="114" description="Rod inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.m_b" valueReference="115" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.e_b" valueReference="116" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_b[1]" valueReference="117" description="Cylinder inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.I_b[2]" valueReference="118" description="Cylinder inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.g" valueReference="119" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.K_p" valueReference="120" description="Pose error gain of eq (19)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s2" min="0" start="14400"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.K_d" valueReference="121" description="Pose error-rate gain of eq (19)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="180"/>
    </ScalarVariable>
    <ScalarVariable name="tfl.K_f" valueReference="122" description="Pressure-loop gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.actuation" valueReference="123" description="0: hydraulic (valves drive the legs); 1: force_cmd drives the mechanics directly, bypassing hydraulics and friction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.R_u" valueReference="124" description="Upper joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.R_d" valueReference="125" description="Lower joint radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.alpha_u" valueReference="126" description="Upper joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.alpha_d" valueReference="127" description="Lower joint pair half-spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965979" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.z_a" valueReference="128" description="Upper joint plane above the platform COM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.l0" valueReference="129" description="Joint-to-joint leg length at home (mid-stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="1.83"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.stroke" valueReference="130" description="Full piston stroke (legs range over l0 ± stroke/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="100" start="0.74"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.m_p" valueReference="131" description="Platform mass with payload" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000000" start="137"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_p[1]" valueReference="132" description="Platform principal inertia about U x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_p[2]" valueReference="133" description="Platform principal inertia about U y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_p[3]" valueReference="134" description="Platform principal inertia about U z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="1000000" start="21"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.m_a" valueReference="135" description="Rod + piston mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.e_a" valueReference="136" description="Rod COM distance from the upper joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_a[1]" valueReference="137" description="Rod inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_a[2]" valueReference="138" description="Rod inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.m_b" valueReference="139" description="Cylinder (barrel + valve) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.e_b" valueReference="140" description="Cylinder COM distance from the lower joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_b[1]" valueReference="141" description="Cylinder inertia, axial" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.I_b[2]" valueReference="142" description="Cylinder inertia, transverse" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="100000" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.g" valueReference="143" description="Gravitational acceleration, acting along −z of L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.A1" valueReference="144" description="Cap-side piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.A2" valueReference="145" description="Rod-side annulus area (&lt;= A1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="1e-6" max="1" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.p_s" valueReference="146" description="Supply pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="100000000" start="7300000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.p_t" valueReference="147" description="Tank pressure (gauge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="10000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.E" valueReference="148" description="Effective bulk modulus of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000000" max="10000000000" start="700000000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.rho" valueReference="149" description="Oil density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="500" max="1500" start="870"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.V_0A" valueReference="150" description="Dead volume of chamber A incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.V_0B" valueReference="151" description="Dead volume of chamber B incl. line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="L" min="1e-7" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.C_d" valueReference="152" description="Orifice discharge coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="1" start="0.61"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.w" valueReference="153" description="Area gradient of each valve land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.0305"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.xv_max" valueReference="154" description="Spool travel to its limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.k_0" valueReference="155" description="Static spool gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/V" min="1e-7" max="0.1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.u_max" valueReference="156" description="Valve command saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.omega_v" valueReference="157" description="Spool natural frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="1" max="100000" start="502.6548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.zeta_v" valueReference="158" description="Spool damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.C_ip" valueReference="159" description="Internal (cross-piston) leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="2e-13"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.C_ep" valueReference="160" description="External leakage coefficient per chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.F_c" valueReference="161" description="Coulomb friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.F_s" valueReference="162" description="Static (breakaway) friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="100000" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.v_s" valueReference="163" description="Stribeck velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-5" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.v_eps" valueReference="164" description="Velocity scale of the tanh smoothing the Coulomb sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.b" valueReference="165" description="Viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.p_transition" valueReference="166" description="Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100" max="1000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.p_cav" valueReference="167" description="Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-101325" max="0" start="-100000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.cavitation_band" valueReference="168" description="Band above p_cav in which the bulk modulus falls from E to 0 (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000" max="1000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.relief_margin" valueReference="169" description="Port relief valves crack at p_s + relief_margin (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="10000000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.relief_gain" valueReference="170" description="Relief flow per pressure above cracking; 0 disables (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="1e-6" start="1.67e-9"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.k_stop" valueReference="171" description="End-stop cushion stiffness outside [0, stroke] (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="100000" max="10000000000" start="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.c_stop" valueReference="172" description="End-stop cushion damping (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.stop_damping_depth" valueReference="173" description="Penetration over which the cushion damping fades in (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.omega_spool_stop" valueReference="174" description="Natural frequency of the spool's limit spring beyond xv_max (proposed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="1" max="1000000" start="5026.548245743669"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[1]" valueReference="175" description="Initial pose (at rest, statically held), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[2]" valueReference="176" description="Initial pose (at rest, statically held), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[3]" valueReference="177" description="Initial pose (at rest, statically held), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[4]" valueReference="178" description="Initial pose (at rest, statically held), roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[5]" valueReference="179" description="Initial pose (at rest, statically held), pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.pose_start[6]" valueReference="180" description="Initial pose (at rest, statically held), yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.sigma_length" valueReference="181" description="Standard deviation of the length sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.sigma_pressure" valueReference="182" description="Standard deviation of the pressure sensor noise (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.noise_seed" valueReference="183" description="Seed of the sensor noise: same seed, same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.tolerance" valueReference="184" description="Integrator local error tolerance, relative to 1 m, 1 m/s, xv_max, p_s (1e-6 meets 1 µm / 0.1 % on the roll test with margins ≈ 17× / 16×)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.macro_step" valueReference="185" description="Longest interval over which the 13-body mass matrix, Coriolis and gravity terms are held (hydraulic mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-5" max="0.01" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.max_rhs_per_ms" valueReference="186" description="Work budget of fmi2DoStep: right-hand-side evaluations per ms of communication step (the project's scenarios need 4-20, the valves slammed into the end stops 5.7); past it the step is discarded with a message naming what limited it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="100" max="2147483647" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.integrator" valueReference="187" description="0: adaptive (error-controlled, fastest on average, cost varies with the motion); 1: fixed, the real-time mode (ROS34PW2 at fixed steps h_fixed, no rejection: 4 right-hand sides per step whatever the motion; tolerance and max_rhs_per_ms then do not apply; accuracy in docs/PERFORMANCE.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stewartplatform.h_fixed" valueReference="188" description="Step of the real-time mode (integrator = 1), default 0.5 ms (8 right-hand sides per ms); each macro_step is split into ceil(macro_step / h_fixed) equal steps, so steps longer than macro_step or the communication step are shortened to them" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-5" max="0.01" start="0.0005"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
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
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="2" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="3" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="4" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="5" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="6" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="7" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="8" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="9" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="10" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="11" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="12" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="13" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="14" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="15" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="16" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="17" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="18" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="19" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="20" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="21" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="22" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="23" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="24" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="25" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="26" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="27" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="28" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="29" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="30" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="31" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="32" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="33" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="34" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="35" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="36" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="37" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="38" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="39" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="40" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="41" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="42" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="43" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="44" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="45" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="46" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="47" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="48" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="49" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="50" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="51" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="52" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="53" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
      <Unknown index="54" dependencies="55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
