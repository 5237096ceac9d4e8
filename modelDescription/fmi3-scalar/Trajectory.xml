<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Trajectory"
  instantiationToken="{48d810c1-f8c8-5dbf-b651-a45e0486c538}"
  description="Reference trajectory with analytic derivatives: the paper&apos;s eq. 19 or a smooth helix"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Trajectory"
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
    modelIdentifier="Trajectory"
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
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2" displayUnit="deg/s2"/>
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
    <Float64 name="eta_d[1]" valueReference="0" description="Desired position and Euler angles, north position x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eta_d[2]" valueReference="1" description="Desired position and Euler angles, east position y" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eta_d[3]" valueReference="2" description="Desired position and Euler angles, down position z" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="eta_d[4]" valueReference="3" description="Desired position and Euler angles, roll angle phi" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eta_d[5]" valueReference="4" description="Desired position and Euler angles, pitch angle theta" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eta_d[6]" valueReference="5" description="Desired position and Euler angles, yaw angle psi" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="eta_d_dot[1]" valueReference="6" description="Desired velocity in NED, north velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eta_d_dot[2]" valueReference="7" description="Desired velocity in NED, east velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eta_d_dot[3]" valueReference="8" description="Desired velocity in NED, down velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="eta_d_dot[4]" valueReference="9" description="Desired velocity in NED, roll rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eta_d_dot[5]" valueReference="10" description="Desired velocity in NED, pitch rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eta_d_dot[6]" valueReference="11" description="Desired velocity in NED, yaw rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="eta_d_ddot[1]" valueReference="12" description="Desired acceleration in NED, north acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="eta_d_ddot[2]" valueReference="13" description="Desired acceleration in NED, east acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="eta_d_ddot[3]" valueReference="14" description="Desired acceleration in NED, down acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="eta_d_ddot[4]" valueReference="15" description="Desired acceleration in NED, roll acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="eta_d_ddot[5]" valueReference="16" description="Desired acceleration in NED, pitch acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="eta_d_ddot[6]" valueReference="17" description="Desired acceleration in NED, yaw acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Int32 name="profile" valueReference="18" description="Reference profile (1 = paper, 2 = helix)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="helix.center_x" valueReference="19" description="Helix centre, north" causality="parameter" variability="fixed" declaredType="m" start="20"/>
    <Float64 name="helix.center_y" valueReference="20" description="Helix centre, east" causality="parameter" variability="fixed" declaredType="m" start="20"/>
    <Float64 name="helix.z0" valueReference="21" description="Helix depth at t = 0 (down positive)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="helix.radius" valueReference="22" description="Helix radius" causality="parameter" variability="fixed" declaredType="m" min="0" start="2"/>
    <Float64 name="helix.period" valueReference="23" description="Time for one turn" causality="parameter" variability="fixed" declaredType="s" min="2.2250738585072014e-308" start="40"/>
    <Float64 name="helix.phase" valueReference="24" description="Phase of the turn at t = 0" causality="parameter" variability="fixed" declaredType="rad" start="-1.5707963267948966"/>
    <Float64 name="helix.climb_rate" valueReference="25" description="dz/dt (negative climbs)" causality="parameter" variability="fixed" declaredType="m/s" start="-0.5"/>
    <Int32 name="helix.heading" valueReference="26" description="Desired heading along the helix (1 = fixed, 2 = tangent)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="helix.psi0" valueReference="27" description="Heading (fixed) or heading offset (tangent)" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Float64 name="time" valueReference="28" description="Simulation time" causality="independent" variability="continuous"/>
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
    <InitialUnknown valueReference="0" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="18 19 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
