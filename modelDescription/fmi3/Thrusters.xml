<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Thrusters"
  instantiationToken="{74968517-32c4-5590-a73b-deda169df731}"
  description="Eight T200 thrusters of a BlueROV2 Heavy: allocation, limits and lag (docs/actuators.md E11, E12)"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Thrusters"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="Thrusters"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning (on unless switched off)"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason (on unless switched off)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason (on unless switched off)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (on unless switched off)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="tau_cmd" valueReference="0" description="Requested force and moment in the body frame; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="input" variability="continuous" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="tau" valueReference="1" description="Force and moment the thrusters produce, B f; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thrust" valueReference="2" description="Thrust of thruster 1" causality="output" variability="continuous" initial="calculated" declaredType="N">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="saturated" valueReference="3" description="Any thruster&apos;s command at its limit (in model exchange: at the last event)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="scale" valueReference="4" description="alpha: the fraction of tau_cmd commanded (1 when producible)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="lag.x" valueReference="5" description="Lag state 1 of thruster 1" causality="output" variability="continuous" initial="calculated">
      <Dimension start="24"/>
    </Float64>
    <Float64 name="lag.x_dot" valueReference="6" description="Rate of lag.x[1]" causality="output" variability="continuous" initial="calculated" derivative="5">
      <Dimension start="24"/>
    </Float64>
    <Float64 name="thruster1.r" valueReference="7" description="Position, body frame of thruster 1; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="0.156 0.111 0.085">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster2.r" valueReference="8" description="Position, body frame of thruster 2; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="0.156 -0.111 0.085">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster3.r" valueReference="9" description="Position, body frame of thruster 3; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="-0.156 0.111 0.085">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster4.r" valueReference="10" description="Position, body frame of thruster 4; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="-0.156 -0.111 0.085">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster5.r" valueReference="11" description="Position, body frame of thruster 5; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="0.12 0.218 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster6.r" valueReference="12" description="Position, body frame of thruster 6; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="0.12 -0.218 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster7.r" valueReference="13" description="Position, body frame of thruster 7; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="-0.12 0.218 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster8.r" valueReference="14" description="Position, body frame of thruster 8; elements: x; y; z" causality="parameter" variability="fixed" declaredType="m" start="-0.12 -0.218 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster1.d" valueReference="15" description="Thrust direction (normalised) of thruster 1; elements: x; y; z" causality="parameter" variability="fixed" start="0.7071067811865476 -0.7071067811865476 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster2.d" valueReference="16" description="Thrust direction (normalised) of thruster 2; elements: x; y; z" causality="parameter" variability="fixed" start="0.7071067811865476 0.7071067811865476 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster3.d" valueReference="17" description="Thrust direction (normalised) of thruster 3; elements: x; y; z" causality="parameter" variability="fixed" start="-0.7071067811865476 -0.7071067811865476 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster4.d" valueReference="18" description="Thrust direction (normalised) of thruster 4; elements: x; y; z" causality="parameter" variability="fixed" start="-0.7071067811865476 0.7071067811865476 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster5.d" valueReference="19" description="Thrust direction (normalised) of thruster 5; elements: x; y; z" causality="parameter" variability="fixed" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster6.d" valueReference="20" description="Thrust direction (normalised) of thruster 6; elements: x; y; z" causality="parameter" variability="fixed" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster7.d" valueReference="21" description="Thrust direction (normalised) of thruster 7; elements: x; y; z" causality="parameter" variability="fixed" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thruster8.d" valueReference="22" description="Thrust direction (normalised) of thruster 8; elements: x; y; z" causality="parameter" variability="fixed" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="thrust_max" valueReference="23" description="Forward limit" causality="parameter" variability="fixed" declaredType="N" min="2.2250738585072014e-308" start="51.5"/>
    <Float64 name="thrust_min" valueReference="24" description="Reverse limit, &lt;= 0" causality="parameter" variability="fixed" declaredType="N" start="-39.9"/>
    <Int32 name="dynamics" valueReference="25" description="How each thrust follows its command (1 = none, 2 = first_order, 3 = von_benzon)" causality="parameter" variability="fixed" min="1" max="3" start="2"/>
    <Float64 name="time_constant" valueReference="26" description="T of first_order" causality="parameter" variability="fixed" declaredType="s" min="2.2250738585072014e-308" start="0.02"/>
    <Float64 name="time" valueReference="27" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="event_indicators" valueReference="28" description="Event indicator (model exchange): an event occurs where it changes sign" causality="local" variability="continuous" initial="calculated">
      <Dimension start="1"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="2" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="3" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="5" dependencies="" dependenciesKind=""/>
    <Output valueReference="6" dependencies="0" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="6" dependencies="0" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="1" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
