<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Current"
  instantiationToken="{ab9559f1-a3f9-50e1-ac3d-86cca065add7}"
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
    <Float64 name="v_c[1]" valueReference="0" description="Current velocity, north" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_c[2]" valueReference="1" description="Current velocity, east" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_c[3]" valueReference="2" description="Current velocity, down" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="V" valueReference="3" description="Current speed now" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="speed" valueReference="4" description="Speed V, or the mean speed of the Gauss-Markov process" causality="parameter" variability="fixed" declaredType="m/s" start="0"/>
    <Float64 name="beta" valueReference="5" description="Direction the current flows towards, from north towards east" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Float64 name="alpha" valueReference="6" description="Vertical angle of the flow, positive downwards (v_c[3] = V sin alpha)" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Boolean name="gauss_markov.enabled" valueReference="7" description="Speed follows V&apos; = -mu (V - speed) + w" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="gauss_markov.mu" valueReference="8" description="Reversion rate mu of the speed" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="0.1"/>
    <Float64 name="gauss_markov.sigma" valueReference="9" description="Intensity sigma: stationary std. dev. sigma/sqrt(2 mu)" causality="parameter" variability="fixed" declaredType="m/s2" min="0" start="0.02"/>
    <Float64 name="gauss_markov.V_min" valueReference="10" description="Lowest speed" causality="parameter" variability="fixed" declaredType="m/s" start="0"/>
    <Float64 name="gauss_markov.V_max" valueReference="11" description="Highest speed" causality="parameter" variability="fixed" declaredType="m/s" start="2"/>
    <Int32 name="gauss_markov.seed" valueReference="12" description="Seed (same seed and steps, same speeds)" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="gauss_markov.event_period" valueReference="13" description="Model exchange: the speed is advanced at time events this far apart" causality="parameter" variability="fixed" declaredType="s" min="2.2250738585072014e-308" start="0.1"/>
    <Float64 name="time" valueReference="14" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="" dependenciesKind=""/>
    <Output valueReference="1" dependencies="" dependenciesKind=""/>
    <Output valueReference="2" dependencies="" dependenciesKind=""/>
    <Output valueReference="3" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="0" dependencies="4 5 6 7 8 9 10 11 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="4 5 6 7 8 9 10 11 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="4 5 6 7 8 9 10 11 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="4 5 6 7 8 9 10 11 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
