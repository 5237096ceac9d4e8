<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Current"
  instantiationToken="{00aaf988-34a5-5975-8662-727d01010b75}"
  description="Ocean current velocity in NED (docs/actuators.md E10), constant or with a seeded Gauss-Markov speed"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Current"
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
    modelIdentifier="Current"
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="s" unit="s"/>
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
    <Float64 name="v_c" valueReference="0" description="Current velocity; elements: north; east; down" causality="output" variability="continuous" initial="calculated" declaredType="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="V" valueReference="1" description="Current speed now" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="speed" valueReference="2" description="Speed V, or the mean speed of the Gauss-Markov process" causality="parameter" variability="fixed" declaredType="m/s" start="0"/>
    <Float64 name="beta" valueReference="3" description="Direction the current flows towards, from north towards east" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Float64 name="alpha" valueReference="4" description="Vertical angle of the flow, positive downwards (v_c[3] = V sin alpha)" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Boolean name="gauss_markov.enabled" valueReference="5" description="Speed follows V&apos; = -mu (V - speed) + w" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="gauss_markov.mu" valueReference="6" description="Reversion rate mu of the speed" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="0.1"/>
    <Float64 name="gauss_markov.sigma" valueReference="7" description="Intensity sigma: stationary std. dev. sigma/sqrt(2 mu)" causality="parameter" variability="fixed" declaredType="m/s2" min="0" start="0.02"/>
    <Float64 name="gauss_markov.V_min" valueReference="8" description="Lowest speed" causality="parameter" variability="fixed" declaredType="m/s" start="0"/>
    <Float64 name="gauss_markov.V_max" valueReference="9" description="Highest speed" causality="parameter" variability="fixed" declaredType="m/s" start="2"/>
    <Int32 name="gauss_markov.seed" valueReference="10" description="Seed (same seed and steps, same speeds)" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="gauss_markov.event_period" valueReference="11" description="Model exchange: the speed is advanced at time events this far apart" causality="parameter" variability="fixed" declaredType="s" min="2.2250738585072014e-308" start="0.1"/>
    <Float64 name="time" valueReference="12" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="" dependenciesKind=""/>
    <Output valueReference="1" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="0" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
