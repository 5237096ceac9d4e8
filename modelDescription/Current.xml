<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Current"
  guid="{26140425-26fb-5bc4-bfc2-c18a7ec367aa}"
  description="Ocean current velocity in NED (docs/actuators.md E10), constant or with a seeded Gauss-Markov speed"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Current"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="Current"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning (on unless switched off)"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason (on unless switched off)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason (on unless switched off)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (on unless switched off)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="200" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="v_c[1]" valueReference="0" description="Current velocity, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="v_c[2]" valueReference="1" description="Current velocity, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="v_c[3]" valueReference="2" description="Current velocity, down" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="V" valueReference="3" description="Current speed now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="speed" valueReference="4" description="Speed V, or the mean speed of the Gauss-Markov process" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="beta" valueReference="5" description="Direction the current flows towards, from north towards east" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="alpha" valueReference="6" description="Vertical angle of the flow, positive downwards (v_c[3] = V sin alpha)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="gauss_markov.enabled" valueReference="7" description="Speed follows V&apos; = -mu (V - speed) + w" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="gauss_markov.mu" valueReference="8" description="Reversion rate mu of the speed" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0.1" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="gauss_markov.sigma" valueReference="9" description="Intensity sigma: stationary std. dev. sigma/sqrt(2 mu)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0.02" min="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="gauss_markov.V_min" valueReference="10" description="Lowest speed" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="gauss_markov.V_max" valueReference="11" description="Highest speed" causality="parameter" variability="fixed">
      <Real unit="m/s" start="2"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="gauss_markov.seed" valueReference="12" description="Seed (same seed and steps, same speeds)" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="gauss_markov.event_period" valueReference="13" description="Model exchange: the speed is advanced at time events this far apart" causality="parameter" variability="fixed">
      <Real unit="s" start="0.1" min="2.2250738585072014e-308"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="" dependenciesKind=""/>
      <Unknown index="2" dependencies="" dependenciesKind=""/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
