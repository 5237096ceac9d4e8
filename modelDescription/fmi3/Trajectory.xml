<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Trajectory"
  instantiationToken="{5289f8c1-1be7-59fd-9396-9cbbf65bf126}"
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
    <Float64 name="eta_d" valueReference="0" description="Desired position and Euler angles; elements: north position x; east position y; down position z; roll angle phi; pitch angle theta; yaw angle psi; units: m, m, m, rad, rad, rad" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_d_dot" valueReference="1" description="Desired velocity in NED; elements: north velocity; east velocity; down velocity; roll rate; pitch rate; yaw rate; units: m/s, m/s, m/s, rad/s, rad/s, rad/s" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_d_ddot" valueReference="2" description="Desired acceleration in NED; elements: north acceleration; east acceleration; down acceleration; roll acceleration; pitch acceleration; yaw acceleration; units: m/s2, m/s2, m/s2, rad/s2, rad/s2, rad/s2" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Int32 name="profile" valueReference="3" description="Reference profile (1 = paper, 2 = helix)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="helix.center_x" valueReference="4" description="Helix centre, north" causality="parameter" variability="fixed" declaredType="m" start="20"/>
    <Float64 name="helix.center_y" valueReference="5" description="Helix centre, east" causality="parameter" variability="fixed" declaredType="m" start="20"/>
    <Float64 name="helix.z0" valueReference="6" description="Helix depth at t = 0 (down positive)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="helix.radius" valueReference="7" description="Helix radius" causality="parameter" variability="fixed" declaredType="m" min="0" start="2"/>
    <Float64 name="helix.period" valueReference="8" description="Time for one turn" causality="parameter" variability="fixed" declaredType="s" min="2.2250738585072014e-308" start="40"/>
    <Float64 name="helix.phase" valueReference="9" description="Phase of the turn at t = 0" causality="parameter" variability="fixed" declaredType="rad" start="-1.5707963267948966"/>
    <Float64 name="helix.climb_rate" valueReference="10" description="dz/dt (negative climbs)" causality="parameter" variability="fixed" declaredType="m/s" start="-0.5"/>
    <Int32 name="helix.heading" valueReference="11" description="Desired heading along the helix (1 = fixed, 2 = tangent)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="helix.psi0" valueReference="12" description="Heading (fixed) or heading offset (tangent)" causality="parameter" variability="fixed" declaredType="rad" start="0"/>
    <Float64 name="time" valueReference="13" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="" dependenciesKind=""/>
    <Output valueReference="1" dependencies="" dependenciesKind=""/>
    <Output valueReference="2" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="0" dependencies="3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
