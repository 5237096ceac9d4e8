<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Trajectory"
  guid="{f85496d9-605f-559e-ad80-90bb356e23b7}"
  description="Reference trajectory with analytic derivatives: the paper&apos;s eq. 19 or a smooth helix"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Trajectory"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="Trajectory"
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
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <ScalarVariable name="eta_d[1]" valueReference="0" description="Desired position and Euler angles, north position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="eta_d[2]" valueReference="1" description="Desired position and Euler angles, east position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="eta_d[3]" valueReference="2" description="Desired position and Euler angles, down position z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="eta_d[4]" valueReference="3" description="Desired position and Euler angles, roll angle phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="eta_d[5]" valueReference="4" description="Desired position and Euler angles, pitch angle theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="eta_d[6]" valueReference="5" description="Desired position and Euler angles, yaw angle psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="eta_d_dot[1]" valueReference="6" description="Desired velocity in NED, north velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="eta_d_dot[2]" valueReference="7" description="Desired velocity in NED, east velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="eta_d_dot[3]" valueReference="8" description="Desired velocity in NED, down velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="eta_d_dot[4]" valueReference="9" description="Desired velocity in NED, roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="eta_d_dot[5]" valueReference="10" description="Desired velocity in NED, pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="eta_d_dot[6]" valueReference="11" description="Desired velocity in NED, yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="eta_d_ddot[1]" valueReference="12" description="Desired acceleration in NED, north acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="eta_d_ddot[2]" valueReference="13" description="Desired acceleration in NED, east acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="eta_d_ddot[3]" valueReference="14" description="Desired acceleration in NED, down acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="eta_d_ddot[4]" valueReference="15" description="Desired acceleration in NED, roll acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="eta_d_ddot[5]" valueReference="16" description="Desired acceleration in NED, pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="eta_d_ddot[6]" valueReference="17" description="Desired acceleration in NED, yaw acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="profile" valueReference="18" description="Reference profile (1 = paper, 2 = helix)" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="helix.center_x" valueReference="19" description="Helix centre, north" causality="parameter" variability="fixed">
      <Real unit="m" start="20"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="helix.center_y" valueReference="20" description="Helix centre, east" causality="parameter" variability="fixed">
      <Real unit="m" start="20"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="helix.z0" valueReference="21" description="Helix depth at t = 0 (down positive)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="helix.radius" valueReference="22" description="Helix radius" causality="parameter" variability="fixed">
      <Real unit="m" start="2" min="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="helix.period" valueReference="23" description="Time for one turn" causality="parameter" variability="fixed">
      <Real unit="s" start="40" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="helix.phase" valueReference="24" description="Phase of the turn at t = 0" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="helix.climb_rate" valueReference="25" description="dz/dt (negative climbs)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="-0.5"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="helix.heading" valueReference="26" description="Desired heading along the helix (1 = fixed, 2 = tangent)" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="helix.psi0" valueReference="27" description="Heading (fixed) or heading offset (tangent)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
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
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
