<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Disturbance"
  instantiationToken="{10e58276-5985-52cc-a3b6-feec3e70690f}"
  description="Sinusoidal disturbance per axis (the paper&apos;s eq. 20 by default), optionally with a seeded random part"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Disturbance"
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
    modelIdentifier="Disturbance"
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning (on unless switched off)"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason (on unless switched off)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason (on unless switched off)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (on unless switched off)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="200" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="tau_d" valueReference="0" description="Disturbance force in the body frame; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="A" valueReference="1" description="Sinusoid amplitude; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="parameter" variability="fixed" start="5 2 3 5 2 1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="omega" valueReference="2" description="Sinusoid angular frequency; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N" causality="parameter" variability="fixed" declaredType="rad/s" start="1.0471975511965976 1.5707963267948966 0.6283185307179586 3.141592653589793 0.7853981633974483 1.5707963267948966">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="phase" valueReference="3" description="Sinusoid phase; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N" causality="parameter" variability="fixed" declaredType="rad" start="1.4660765716752369 -0.3141592653589793 -4.084070449666731 1.4660765716752369 -0.3141592653589793 -7.068583470577034">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="offset" valueReference="4" description="Constant part; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="parameter" variability="fixed" start="4 0 -5 7 0 -5">
      <Dimension start="6"/>
    </Float64>
    <Boolean name="random.enabled" valueReference="5" description="Add the seeded random part" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="random.seed" valueReference="6" description="Seed of the random part (same seed, same disturbance)" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="random.std_dev" valueReference="7" description="Standard deviation of the random part; elements: surge force X; sway force Y; heave force Z; roll moment K; pitch moment M; yaw moment N; units: N, N, N, N.m, N.m, N.m" causality="parameter" variability="fixed" min="0" start="1 1 1 1 1 1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="random.max_omega" valueReference="8" description="Highest angular frequency in the random part" causality="parameter" variability="fixed" declaredType="rad/s" min="2.2250738585072014e-308" start="3"/>
    <Float64 name="time" valueReference="9" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="0" dependencies="1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
