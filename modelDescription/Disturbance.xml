<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Disturbance"
  guid="{0462c084-25ee-5a10-a564-7c29bd610246}"
  description="Sinusoidal disturbance per axis (the paper&apos;s eq. 20 by default), optionally with a seeded random part"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Disturbance"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="Disturbance"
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
    <ScalarVariable name="tau_d[1]" valueReference="0" description="Disturbance force in the body frame, surge force X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tau_d[2]" valueReference="1" description="Disturbance force in the body frame, sway force Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="tau_d[3]" valueReference="2" description="Disturbance force in the body frame, heave force Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tau_d[4]" valueReference="3" description="Disturbance force in the body frame, roll moment K" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="tau_d[5]" valueReference="4" description="Disturbance force in the body frame, pitch moment M" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="tau_d[6]" valueReference="5" description="Disturbance force in the body frame, yaw moment N" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="A[1]" valueReference="6" description="Sinusoid amplitude, surge force X" causality="parameter" variability="fixed">
      <Real unit="N" start="5"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="A[2]" valueReference="7" description="Sinusoid amplitude, sway force Y" causality="parameter" variability="fixed">
      <Real unit="N" start="2"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="A[3]" valueReference="8" description="Sinusoid amplitude, heave force Z" causality="parameter" variability="fixed">
      <Real unit="N" start="3"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="A[4]" valueReference="9" description="Sinusoid amplitude, roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m" start="5"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="A[5]" valueReference="10" description="Sinusoid amplitude, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m" start="2"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="A[6]" valueReference="11" description="Sinusoid amplitude, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="omega[1]" valueReference="12" description="Sinusoid angular frequency, surge force X" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="omega[2]" valueReference="13" description="Sinusoid angular frequency, sway force Y" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="omega[3]" valueReference="14" description="Sinusoid angular frequency, heave force Z" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.6283185307179586"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="omega[4]" valueReference="15" description="Sinusoid angular frequency, roll moment K" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="omega[5]" valueReference="16" description="Sinusoid angular frequency, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="omega[6]" valueReference="17" description="Sinusoid angular frequency, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="phase[1]" valueReference="18" description="Sinusoid phase, surge force X" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.4660765716752369"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="phase[2]" valueReference="19" description="Sinusoid phase, sway force Y" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.3141592653589793"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="phase[3]" valueReference="20" description="Sinusoid phase, heave force Z" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-4.084070449666731"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="phase[4]" valueReference="21" description="Sinusoid phase, roll moment K" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.4660765716752369"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="phase[5]" valueReference="22" description="Sinusoid phase, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.3141592653589793"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="phase[6]" valueReference="23" description="Sinusoid phase, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-7.068583470577034"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="offset[1]" valueReference="24" description="Constant part, surge force X" causality="parameter" variability="fixed">
      <Real unit="N" start="4"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="offset[2]" valueReference="25" description="Constant part, sway force Y" causality="parameter" variability="fixed">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="offset[3]" valueReference="26" description="Constant part, heave force Z" causality="parameter" variability="fixed">
      <Real unit="N" start="-5"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="offset[4]" valueReference="27" description="Constant part, roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m" start="7"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="offset[5]" valueReference="28" description="Constant part, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="offset[6]" valueReference="29" description="Constant part, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-5"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="random.enabled" valueReference="30" description="Add the seeded random part" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="random.seed" valueReference="31" description="Seed of the random part (same seed, same disturbance)" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="random.std_dev[1]" valueReference="32" description="Standard deviation of the random part, surge force X" causality="parameter" variability="fixed">
      <Real unit="N" start="1" min="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="random.std_dev[2]" valueReference="33" description="Standard deviation of the random part, sway force Y" causality="parameter" variability="fixed">
      <Real unit="N" start="1" min="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="random.std_dev[3]" valueReference="34" description="Standard deviation of the random part, heave force Z" causality="parameter" variability="fixed">
      <Real unit="N" start="1" min="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="random.std_dev[4]" valueReference="35" description="Standard deviation of the random part, roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1" min="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="random.std_dev[5]" valueReference="36" description="Standard deviation of the random part, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1" min="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="random.std_dev[6]" valueReference="37" description="Standard deviation of the random part, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1" min="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="random.max_omega" valueReference="38" description="Highest angular frequency in the random part" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="" dependenciesKind=""/>
      <Unknown index="2" dependencies="" dependenciesKind=""/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
