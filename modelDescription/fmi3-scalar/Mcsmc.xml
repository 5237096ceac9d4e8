<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Mcsmc"
  instantiationToken="{127428c4-f3c9-59a5-aed9-680ace1e374d}"
  description="Model-compensated sliding mode trajectory-tracking controller (docs/model.md E8)"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Mcsmc"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="Mcsmc"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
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
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m.s2/rad2" unit="N.m.s2/rad2"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.s2/m2" unit="N.s2/m2"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m" unit="kg.m"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2" displayUnit="deg/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning (on unless switched off)"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason (on unless switched off)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason (on unless switched off)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (on unless switched off)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.0005"/>
  <ModelVariables>
    <Float64 name="eta[1]" valueReference="0" description="Measured position and Euler angles in NED, north position x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta[2]" valueReference="1" description="Measured position and Euler angles in NED, east position y" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta[3]" valueReference="2" description="Measured position and Euler angles in NED, down position z" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta[4]" valueReference="3" description="Measured position and Euler angles in NED, roll angle phi" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="eta[5]" valueReference="4" description="Measured position and Euler angles in NED, pitch angle theta" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="eta[6]" valueReference="5" description="Measured position and Euler angles in NED, yaw angle psi" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="nu[1]" valueReference="6" description="Measured body-frame velocity, surge velocity u" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="nu[2]" valueReference="7" description="Measured body-frame velocity, sway velocity v" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="nu[3]" valueReference="8" description="Measured body-frame velocity, heave velocity w" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="nu[4]" valueReference="9" description="Measured body-frame velocity, roll rate p" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="nu[5]" valueReference="10" description="Measured body-frame velocity, pitch rate q" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="nu[6]" valueReference="11" description="Measured body-frame velocity, yaw rate r" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="eta_d[1]" valueReference="12" description="Desired position and Euler angles, north position x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta_d[2]" valueReference="13" description="Desired position and Euler angles, east position y" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta_d[3]" valueReference="14" description="Desired position and Euler angles, down position z" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="eta_d[4]" valueReference="15" description="Desired position and Euler angles, roll angle phi" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="eta_d[5]" valueReference="16" description="Desired position and Euler angles, pitch angle theta" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="eta_d[6]" valueReference="17" description="Desired position and Euler angles, yaw angle psi" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="eta_d_dot[1]" valueReference="18" description="Desired velocity in NED, north velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="eta_d_dot[2]" valueReference="19" description="Desired velocity in NED, east velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="eta_d_dot[3]" valueReference="20" description="Desired velocity in NED, down velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="eta_d_dot[4]" valueReference="21" description="Desired velocity in NED, roll rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="eta_d_dot[5]" valueReference="22" description="Desired velocity in NED, pitch rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="eta_d_dot[6]" valueReference="23" description="Desired velocity in NED, yaw rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="eta_d_ddot[1]" valueReference="24" description="Desired acceleration in NED, north acceleration" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="eta_d_ddot[2]" valueReference="25" description="Desired acceleration in NED, east acceleration" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="eta_d_ddot[3]" valueReference="26" description="Desired acceleration in NED, down acceleration" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="eta_d_ddot[4]" valueReference="27" description="Desired acceleration in NED, roll acceleration" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="eta_d_ddot[5]" valueReference="28" description="Desired acceleration in NED, pitch acceleration" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="eta_d_ddot[6]" valueReference="29" description="Desired acceleration in NED, yaw acceleration" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="tau[1]" valueReference="30" description="Commanded thrust in the body frame, surge force X" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tau[2]" valueReference="31" description="Commanded thrust in the body frame, sway force Y" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tau[3]" valueReference="32" description="Commanded thrust in the body frame, heave force Z" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tau[4]" valueReference="33" description="Commanded thrust in the body frame, roll moment K" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau[5]" valueReference="34" description="Commanded thrust in the body frame, pitch moment M" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau[6]" valueReference="35" description="Commanded thrust in the body frame, yaw moment N" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="s[1]" valueReference="36" description="Sliding variable s = nu - nu_r, surge velocity u" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="s[2]" valueReference="37" description="Sliding variable s = nu - nu_r, sway velocity v" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="s[3]" valueReference="38" description="Sliding variable s = nu - nu_r, heave velocity w" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="s[4]" valueReference="39" description="Sliding variable s = nu - nu_r, roll rate p" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="s[5]" valueReference="40" description="Sliding variable s = nu - nu_r, pitch rate q" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="s[6]" valueReference="41" description="Sliding variable s = nu - nu_r, yaw rate r" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="V" valueReference="42" description="Lyapunov function V = 1/2 s&apos; M s" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="m" valueReference="43" description="nominal model mass m" causality="parameter" variability="fixed" declaredType="kg" min="2.2250738585072014e-308" start="13.5"/>
    <Float64 name="rho" valueReference="44" description="water density rho" causality="parameter" variability="fixed" declaredType="kg/m3" min="2.2250738585072014e-308" start="1000"/>
    <Float64 name="volume" valueReference="45" description="nominal model displaced volume (buoyancy B = rho g volume)" causality="parameter" variability="fixed" declaredType="m3" min="0" start="0.0134"/>
    <Float64 name="g" valueReference="46" description="gravitational acceleration g" causality="parameter" variability="fixed" declaredType="m/s2" min="2.2250738585072014e-308" start="9.82"/>
    <Float64 name="r_g[1]" valueReference="47" description="nominal model centre of gravity in the body frame, x (forward)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="r_g[2]" valueReference="48" description="nominal model centre of gravity in the body frame, y (starboard)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="r_g[3]" valueReference="49" description="nominal model centre of gravity in the body frame, z (down)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="r_b[1]" valueReference="50" description="nominal model centre of buoyancy in the body frame, x (forward)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="r_b[2]" valueReference="51" description="nominal model centre of buoyancy in the body frame, y (starboard)" causality="parameter" variability="fixed" declaredType="m" start="0"/>
    <Float64 name="r_b[3]" valueReference="52" description="nominal model centre of buoyancy in the body frame, z (down)" causality="parameter" variability="fixed" declaredType="m" start="-0.01"/>
    <Float64 name="I_g[1,1]" valueReference="53" description="nominal model inertia about the centre of gravity, xx (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.26"/>
    <Float64 name="I_g[1,2]" valueReference="54" description="nominal model inertia about the centre of gravity, xy (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[1,3]" valueReference="55" description="nominal model inertia about the centre of gravity, xz (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[2,1]" valueReference="56" description="nominal model inertia about the centre of gravity, yx (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[2,2]" valueReference="57" description="nominal model inertia about the centre of gravity, yy (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.23"/>
    <Float64 name="I_g[2,3]" valueReference="58" description="nominal model inertia about the centre of gravity, yz (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[3,1]" valueReference="59" description="nominal model inertia about the centre of gravity, zx (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[3,2]" valueReference="60" description="nominal model inertia about the centre of gravity, zy (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="I_g[3,3]" valueReference="61" description="nominal model inertia about the centre of gravity, zz (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.37"/>
    <Float64 name="M_A[1,1]" valueReference="62" description="nominal model added mass, surge force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="6.36"/>
    <Float64 name="M_A[1,2]" valueReference="63" description="nominal model added mass, surge force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[1,3]" valueReference="64" description="nominal model added mass, surge force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[1,4]" valueReference="65" description="nominal model added mass, surge force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[1,5]" valueReference="66" description="nominal model added mass, surge force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[1,6]" valueReference="67" description="nominal model added mass, surge force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[2,1]" valueReference="68" description="nominal model added mass, sway force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[2,2]" valueReference="69" description="nominal model added mass, sway force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="7.12"/>
    <Float64 name="M_A[2,3]" valueReference="70" description="nominal model added mass, sway force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[2,4]" valueReference="71" description="nominal model added mass, sway force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[2,5]" valueReference="72" description="nominal model added mass, sway force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[2,6]" valueReference="73" description="nominal model added mass, sway force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[3,1]" valueReference="74" description="nominal model added mass, heave force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[3,2]" valueReference="75" description="nominal model added mass, heave force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="0"/>
    <Float64 name="M_A[3,3]" valueReference="76" description="nominal model added mass, heave force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg" start="18.68"/>
    <Float64 name="M_A[3,4]" valueReference="77" description="nominal model added mass, heave force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[3,5]" valueReference="78" description="nominal model added mass, heave force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[3,6]" valueReference="79" description="nominal model added mass, heave force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[4,1]" valueReference="80" description="nominal model added mass, roll force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[4,2]" valueReference="81" description="nominal model added mass, roll force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[4,3]" valueReference="82" description="nominal model added mass, roll force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[4,4]" valueReference="83" description="nominal model added mass, roll force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.189"/>
    <Float64 name="M_A[4,5]" valueReference="84" description="nominal model added mass, roll force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[4,6]" valueReference="85" description="nominal model added mass, roll force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[5,1]" valueReference="86" description="nominal model added mass, pitch force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[5,2]" valueReference="87" description="nominal model added mass, pitch force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[5,3]" valueReference="88" description="nominal model added mass, pitch force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[5,4]" valueReference="89" description="nominal model added mass, pitch force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[5,5]" valueReference="90" description="nominal model added mass, pitch force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.135"/>
    <Float64 name="M_A[5,6]" valueReference="91" description="nominal model added mass, pitch force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[6,1]" valueReference="92" description="nominal model added mass, yaw force from surge acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[6,2]" valueReference="93" description="nominal model added mass, yaw force from sway acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[6,3]" valueReference="94" description="nominal model added mass, yaw force from heave acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m" start="0"/>
    <Float64 name="M_A[6,4]" valueReference="95" description="nominal model added mass, yaw force from roll acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[6,5]" valueReference="96" description="nominal model added mass, yaw force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0"/>
    <Float64 name="M_A[6,6]" valueReference="97" description="nominal model added mass, yaw force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.222"/>
    <Float64 name="D_L[1]" valueReference="98" description="nominal model linear damping, surge force X" causality="parameter" variability="fixed" declaredType="N.s/m" min="0" start="13.7"/>
    <Float64 name="D_L[2]" valueReference="99" description="nominal model linear damping, sway force Y" causality="parameter" variability="fixed" declaredType="N.s/m" min="0" start="0"/>
    <Float64 name="D_L[3]" valueReference="100" description="nominal model linear damping, heave force Z" causality="parameter" variability="fixed" declaredType="N.s/m" min="0" start="33"/>
    <Float64 name="D_L[4]" valueReference="101" description="nominal model linear damping, roll moment K" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="0" start="0"/>
    <Float64 name="D_L[5]" valueReference="102" description="nominal model linear damping, pitch moment M" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="0" start="0.8"/>
    <Float64 name="D_L[6]" valueReference="103" description="nominal model linear damping, yaw moment N" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="0" start="0"/>
    <Float64 name="D_Q[1]" valueReference="104" description="nominal model quadratic damping, surge force X" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0" start="141"/>
    <Float64 name="D_Q[2]" valueReference="105" description="nominal model quadratic damping, sway force Y" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0" start="217"/>
    <Float64 name="D_Q[3]" valueReference="106" description="nominal model quadratic damping, heave force Z" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0" start="190"/>
    <Float64 name="D_Q[4]" valueReference="107" description="nominal model quadratic damping, roll moment K" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0" start="1.19"/>
    <Float64 name="D_Q[5]" valueReference="108" description="nominal model quadratic damping, pitch moment M" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0" start="0.47"/>
    <Float64 name="D_Q[6]" valueReference="109" description="nominal model quadratic damping, yaw moment N" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0" start="1.5"/>
    <Float64 name="tau_max[1]" valueReference="110" description="Thrust limit |tau| &lt;= tau_max (0: no limit), surge force X" causality="parameter" variability="fixed" declaredType="N" min="0" start="0"/>
    <Float64 name="tau_max[2]" valueReference="111" description="Thrust limit |tau| &lt;= tau_max (0: no limit), sway force Y" causality="parameter" variability="fixed" declaredType="N" min="0" start="0"/>
    <Float64 name="tau_max[3]" valueReference="112" description="Thrust limit |tau| &lt;= tau_max (0: no limit), heave force Z" causality="parameter" variability="fixed" declaredType="N" min="0" start="0"/>
    <Float64 name="tau_max[4]" valueReference="113" description="Thrust limit |tau| &lt;= tau_max (0: no limit), roll moment K" causality="parameter" variability="fixed" declaredType="N.m" min="0" start="0"/>
    <Float64 name="tau_max[5]" valueReference="114" description="Thrust limit |tau| &lt;= tau_max (0: no limit), pitch moment M" causality="parameter" variability="fixed" declaredType="N.m" min="0" start="0"/>
    <Float64 name="tau_max[6]" valueReference="115" description="Thrust limit |tau| &lt;= tau_max (0: no limit), yaw moment N" causality="parameter" variability="fixed" declaredType="N.m" min="0" start="0"/>
    <Float64 name="sigma[1]" valueReference="116" description="Error gain sigma, surge velocity u" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="sigma[2]" valueReference="117" description="Error gain sigma, sway velocity v" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="sigma[3]" valueReference="118" description="Error gain sigma, heave velocity w" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="sigma[4]" valueReference="119" description="Error gain sigma, roll rate p" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="sigma[5]" valueReference="120" description="Error gain sigma, pitch rate q" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="sigma[6]" valueReference="121" description="Error gain sigma, yaw rate r" causality="parameter" variability="fixed" declaredType="1/s" min="2.2250738585072014e-308" start="10"/>
    <Float64 name="K_D[1]" valueReference="122" description="Sliding-variable gain K_D, surge velocity u" causality="parameter" variability="fixed" declaredType="N.s/m" min="2.2250738585072014e-308" start="1000"/>
    <Float64 name="K_D[2]" valueReference="123" description="Sliding-variable gain K_D, sway velocity v" causality="parameter" variability="fixed" declaredType="N.s/m" min="2.2250738585072014e-308" start="1000"/>
    <Float64 name="K_D[3]" valueReference="124" description="Sliding-variable gain K_D, heave velocity w" causality="parameter" variability="fixed" declaredType="N.s/m" min="2.2250738585072014e-308" start="1000"/>
    <Float64 name="K_D[4]" valueReference="125" description="Sliding-variable gain K_D, roll rate p" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="2.2250738585072014e-308" start="500"/>
    <Float64 name="K_D[5]" valueReference="126" description="Sliding-variable gain K_D, pitch rate q" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="2.2250738585072014e-308" start="1000"/>
    <Float64 name="K_D[6]" valueReference="127" description="Sliding-variable gain K_D, yaw rate r" causality="parameter" variability="fixed" declaredType="N.m.s/rad" min="2.2250738585072014e-308" start="500"/>
    <Int32 name="formulation" valueReference="128" description="Reference velocity: frame-consistent (docs/model.md E8) or the paper&apos;s literal eq. 14 (1 = frame_consistent, 2 = paper_literal)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="time" valueReference="129" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
