<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Trajectory" instantiationToken="{cf26d9e3-d0ac-5906-ba1f-1a768fe9e7a9}" description="Reference pose for the Stewart platform: one sinusoid per DOF with a smooth fade-in" version="0.1.0" generationTool="stewart 0.1.0 (Rust FMI 3.0 layer)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Trajectory" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="Hz">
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
    <Float64 name="time" valueReference="43" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pose_ref[1]" valueReference="0" description="Reference pose, surge x" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[2]" valueReference="1" description="Reference pose, sway y" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[3]" valueReference="2" description="Reference pose, heave z" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="pose_ref[4]" valueReference="3" description="Reference pose, roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_ref[5]" valueReference="4" description="Reference pose, pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_ref[6]" valueReference="5" description="Reference pose, yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pose_ref_dot[1]" valueReference="6" description="Reference pose rate, surge x" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_ref_dot[2]" valueReference="7" description="Reference pose rate, sway y" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_ref_dot[3]" valueReference="8" description="Reference pose rate, heave z" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="pose_ref_dot[4]" valueReference="9" description="Reference pose rate, roll" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pose_ref_dot[5]" valueReference="10" description="Reference pose rate, pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pose_ref_dot[6]" valueReference="11" description="Reference pose rate, yaw" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pose_ref_ddot[1]" valueReference="12" description="Reference pose acceleration, surge x" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pose_ref_ddot[2]" valueReference="13" description="Reference pose acceleration, sway y" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pose_ref_ddot[3]" valueReference="14" description="Reference pose acceleration, heave z" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pose_ref_ddot[4]" valueReference="15" description="Reference pose acceleration, roll" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="pose_ref_ddot[5]" valueReference="16" description="Reference pose acceleration, pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="pose_ref_ddot[6]" valueReference="17" description="Reference pose acceleration, yaw" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="amplitude[1]" valueReference="18" description="Sinusoid amplitude, surge x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="amplitude[2]" valueReference="19" description="Sinusoid amplitude, sway y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="amplitude[3]" valueReference="20" description="Sinusoid amplitude, heave z" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="amplitude[4]" valueReference="21" description="Sinusoid amplitude, roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="amplitude[5]" valueReference="22" description="Sinusoid amplitude, pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="amplitude[6]" valueReference="23" description="Sinusoid amplitude, yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg" min="0"/>
    <Float64 name="frequency" valueReference="24" description="Sinusoid frequency" causality="parameter" variability="fixed" initial="exact" start="2.5 1 3 1.5 1 2" unit="Hz" min="0" max="1000">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="phase" valueReference="30" description="Sinusoid phase at t = 0" causality="parameter" variability="fixed" initial="exact" start="0 0 0 0 0 0" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="offset[1]" valueReference="36" description="Constant offset, surge x" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="offset[2]" valueReference="37" description="Constant offset, sway y" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="offset[3]" valueReference="38" description="Constant offset, heave z" causality="parameter" variability="fixed" initial="exact" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="offset[4]" valueReference="39" description="Constant offset, roll" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="offset[5]" valueReference="40" description="Constant offset, pitch" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="offset[6]" valueReference="41" description="Constant offset, yaw" causality="parameter" variability="fixed" initial="exact" start="0" unit="rad" displayUnit="deg"/>
    <Float64 name="ramp_time" valueReference="42" description="Duration of the smooth fade-in of the amplitude" causality="parameter" variability="fixed" initial="exact" start="0.5" unit="s" displayUnit="ms" min="0" max="1000"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="" dependenciesKind=""/>
    <Output valueReference="1" dependencies="" dependenciesKind=""/>
    <Output valueReference="2" dependencies="" dependenciesKind=""/>
    <Output valueReference="3" dependencies="" dependenciesKind=""/>
    <Output valueReference="4" dependencies="" dependenciesKind=""/>
    <Output valueReference="5" dependencies="" dependenciesKind=""/>
    <Output valueReference="6" dependencies="" dependenciesKind=""/>
    <Output valueReference="7" dependencies="" dependenciesKind=""/>
    <Output valueReference="8" dependencies="" dependenciesKind=""/>
    <Output valueReference="9" dependencies="" dependenciesKind=""/>
    <Output valueReference="10" dependencies="" dependenciesKind=""/>
    <Output valueReference="11" dependencies="" dependenciesKind=""/>
    <Output valueReference="12" dependencies="" dependenciesKind=""/>
    <Output valueReference="13" dependencies="" dependenciesKind=""/>
    <Output valueReference="14" dependencies="" dependenciesKind=""/>
    <Output valueReference="15" dependencies="" dependenciesKind=""/>
    <Output valueReference="16" dependencies="" dependenciesKind=""/>
    <Output valueReference="17" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="0" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="18 19 20 21 22 23 24 30 36 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
