<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Lsm"
  guid="{aa030690-c998-5252-aa7f-375012738ab4}"
  description="Conventional sliding mode trajectory-tracking controller with saturation (docs/model.md E7)"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Lsm"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="Lsm"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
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
    <Unit name="m.s">
      <BaseUnit m="1" s="1"/>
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
    <Unit name="rad.s">
      <BaseUnit s="1" rad="1"/>
      <DisplayUnit name="deg.s" factor="57.29577951308232"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning (on unless switched off)"/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard, with the reason (on unless switched off)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason (on unless switched off)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (on unless switched off)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (debug logging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.0005"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="eta[1]" valueReference="0" description="Measured position and Euler angles in NED, north position x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="eta[2]" valueReference="1" description="Measured position and Euler angles in NED, east position y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="eta[3]" valueReference="2" description="Measured position and Euler angles in NED, down position z" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="eta[4]" valueReference="3" description="Measured position and Euler angles in NED, roll angle phi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="eta[5]" valueReference="4" description="Measured position and Euler angles in NED, pitch angle theta" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="eta[6]" valueReference="5" description="Measured position and Euler angles in NED, yaw angle psi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="nu[1]" valueReference="6" description="Measured body-frame velocity, surge velocity u" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="nu[2]" valueReference="7" description="Measured body-frame velocity, sway velocity v" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="nu[3]" valueReference="8" description="Measured body-frame velocity, heave velocity w" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="nu[4]" valueReference="9" description="Measured body-frame velocity, roll rate p" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="nu[5]" valueReference="10" description="Measured body-frame velocity, pitch rate q" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="nu[6]" valueReference="11" description="Measured body-frame velocity, yaw rate r" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="eta_d[1]" valueReference="12" description="Desired position and Euler angles, north position x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="eta_d[2]" valueReference="13" description="Desired position and Euler angles, east position y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="eta_d[3]" valueReference="14" description="Desired position and Euler angles, down position z" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="eta_d[4]" valueReference="15" description="Desired position and Euler angles, roll angle phi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="eta_d[5]" valueReference="16" description="Desired position and Euler angles, pitch angle theta" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="eta_d[6]" valueReference="17" description="Desired position and Euler angles, yaw angle psi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="eta_d_dot[1]" valueReference="18" description="Desired velocity in NED, north velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="eta_d_dot[2]" valueReference="19" description="Desired velocity in NED, east velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="eta_d_dot[3]" valueReference="20" description="Desired velocity in NED, down velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="eta_d_dot[4]" valueReference="21" description="Desired velocity in NED, roll rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="eta_d_dot[5]" valueReference="22" description="Desired velocity in NED, pitch rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="eta_d_dot[6]" valueReference="23" description="Desired velocity in NED, yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="eta_d_ddot[1]" valueReference="24" description="Desired acceleration in NED, north acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="eta_d_ddot[2]" valueReference="25" description="Desired acceleration in NED, east acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="eta_d_ddot[3]" valueReference="26" description="Desired acceleration in NED, down acceleration" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="eta_d_ddot[4]" valueReference="27" description="Desired acceleration in NED, roll acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="eta_d_ddot[5]" valueReference="28" description="Desired acceleration in NED, pitch acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="eta_d_ddot[6]" valueReference="29" description="Desired acceleration in NED, yaw acceleration" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="tau[1]" valueReference="30" description="Commanded thrust in the body frame, surge force X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="tau[2]" valueReference="31" description="Commanded thrust in the body frame, sway force Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="tau[3]" valueReference="32" description="Commanded thrust in the body frame, heave force Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="tau[4]" valueReference="33" description="Commanded thrust in the body frame, roll moment K" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="tau[5]" valueReference="34" description="Commanded thrust in the body frame, pitch moment M" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="tau[6]" valueReference="35" description="Commanded thrust in the body frame, yaw moment N" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="S[1]" valueReference="36" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="S[2]" valueReference="37" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="S[3]" valueReference="38" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, down" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="S[4]" valueReference="39" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="S[5]" valueReference="40" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="S[6]" valueReference="41" description="Sliding surface S = d(eta_err)/dt + Lambda eta_err, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="V" valueReference="42" description="Lyapunov function V = 1/2 S&apos;S (mixed units)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="m" valueReference="43" description="nominal model mass m" causality="parameter" variability="fixed">
      <Real unit="kg" start="13.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="rho" valueReference="44" description="water density rho" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="1000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="volume" valueReference="45" description="nominal model displaced volume (buoyancy B = rho g volume)" causality="parameter" variability="fixed">
      <Real unit="m3" start="0.0134" min="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="g" valueReference="46" description="gravitational acceleration g" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.82" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="r_g[1]" valueReference="47" description="nominal model centre of gravity in the body frame, x (forward)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="r_g[2]" valueReference="48" description="nominal model centre of gravity in the body frame, y (starboard)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="r_g[3]" valueReference="49" description="nominal model centre of gravity in the body frame, z (down)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="r_b[1]" valueReference="50" description="nominal model centre of buoyancy in the body frame, x (forward)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="r_b[2]" valueReference="51" description="nominal model centre of buoyancy in the body frame, y (starboard)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="r_b[3]" valueReference="52" description="nominal model centre of buoyancy in the body frame, z (down)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.01"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="I_g[1,1]" valueReference="53" description="nominal model inertia about the centre of gravity, xx (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.26"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="I_g[1,2]" valueReference="54" description="nominal model inertia about the centre of gravity, xy (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="I_g[1,3]" valueReference="55" description="nominal model inertia about the centre of gravity, xz (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="I_g[2,1]" valueReference="56" description="nominal model inertia about the centre of gravity, yx (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="I_g[2,2]" valueReference="57" description="nominal model inertia about the centre of gravity, yy (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.23"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="I_g[2,3]" valueReference="58" description="nominal model inertia about the centre of gravity, yz (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="I_g[3,1]" valueReference="59" description="nominal model inertia about the centre of gravity, zx (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="I_g[3,2]" valueReference="60" description="nominal model inertia about the centre of gravity, zy (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="I_g[3,3]" valueReference="61" description="nominal model inertia about the centre of gravity, zz (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.37"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="M_A[1,1]" valueReference="62" description="nominal model added mass, surge force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="6.36"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="M_A[1,2]" valueReference="63" description="nominal model added mass, surge force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="M_A[1,3]" valueReference="64" description="nominal model added mass, surge force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="M_A[1,4]" valueReference="65" description="nominal model added mass, surge force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="M_A[1,5]" valueReference="66" description="nominal model added mass, surge force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="M_A[1,6]" valueReference="67" description="nominal model added mass, surge force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="M_A[2,1]" valueReference="68" description="nominal model added mass, sway force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="M_A[2,2]" valueReference="69" description="nominal model added mass, sway force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="7.12"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="M_A[2,3]" valueReference="70" description="nominal model added mass, sway force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="M_A[2,4]" valueReference="71" description="nominal model added mass, sway force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="M_A[2,5]" valueReference="72" description="nominal model added mass, sway force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="M_A[2,6]" valueReference="73" description="nominal model added mass, sway force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="M_A[3,1]" valueReference="74" description="nominal model added mass, heave force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="M_A[3,2]" valueReference="75" description="nominal model added mass, heave force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="M_A[3,3]" valueReference="76" description="nominal model added mass, heave force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg" start="18.68"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="M_A[3,4]" valueReference="77" description="nominal model added mass, heave force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="M_A[3,5]" valueReference="78" description="nominal model added mass, heave force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="M_A[3,6]" valueReference="79" description="nominal model added mass, heave force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="M_A[4,1]" valueReference="80" description="nominal model added mass, roll force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="M_A[4,2]" valueReference="81" description="nominal model added mass, roll force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="M_A[4,3]" valueReference="82" description="nominal model added mass, roll force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="M_A[4,4]" valueReference="83" description="nominal model added mass, roll force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.189"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="M_A[4,5]" valueReference="84" description="nominal model added mass, roll force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="M_A[4,6]" valueReference="85" description="nominal model added mass, roll force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="M_A[5,1]" valueReference="86" description="nominal model added mass, pitch force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="M_A[5,2]" valueReference="87" description="nominal model added mass, pitch force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="M_A[5,3]" valueReference="88" description="nominal model added mass, pitch force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="M_A[5,4]" valueReference="89" description="nominal model added mass, pitch force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="M_A[5,5]" valueReference="90" description="nominal model added mass, pitch force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.135"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="M_A[5,6]" valueReference="91" description="nominal model added mass, pitch force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="M_A[6,1]" valueReference="92" description="nominal model added mass, yaw force from surge acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="M_A[6,2]" valueReference="93" description="nominal model added mass, yaw force from sway acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="M_A[6,3]" valueReference="94" description="nominal model added mass, yaw force from heave acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="M_A[6,4]" valueReference="95" description="nominal model added mass, yaw force from roll acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="M_A[6,5]" valueReference="96" description="nominal model added mass, yaw force from pitch acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="M_A[6,6]" valueReference="97" description="nominal model added mass, yaw force from yaw acceleration (symmetrised)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.222"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="D_L[1]" valueReference="98" description="nominal model linear damping, surge force X" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="13.7" min="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="D_L[2]" valueReference="99" description="nominal model linear damping, sway force Y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="D_L[3]" valueReference="100" description="nominal model linear damping, heave force Z" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="33" min="0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="D_L[4]" valueReference="101" description="nominal model linear damping, roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="D_L[5]" valueReference="102" description="nominal model linear damping, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.8" min="0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="D_L[6]" valueReference="103" description="nominal model linear damping, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="D_Q[1]" valueReference="104" description="nominal model quadratic damping, surge force X" causality="parameter" variability="fixed">
      <Real unit="N.s2/m2" start="141" min="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="D_Q[2]" valueReference="105" description="nominal model quadratic damping, sway force Y" causality="parameter" variability="fixed">
      <Real unit="N.s2/m2" start="217" min="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="D_Q[3]" valueReference="106" description="nominal model quadratic damping, heave force Z" causality="parameter" variability="fixed">
      <Real unit="N.s2/m2" start="190" min="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="D_Q[4]" valueReference="107" description="nominal model quadratic damping, roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m.s2/rad2" start="1.19" min="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="D_Q[5]" valueReference="108" description="nominal model quadratic damping, pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m.s2/rad2" start="0.47" min="0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="D_Q[6]" valueReference="109" description="nominal model quadratic damping, yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m.s2/rad2" start="1.5" min="0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="tau_max[1]" valueReference="110" description="Thrust limit |tau| &lt;= tau_max (0: no limit), surge force X" causality="parameter" variability="fixed">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="tau_max[2]" valueReference="111" description="Thrust limit |tau| &lt;= tau_max (0: no limit), sway force Y" causality="parameter" variability="fixed">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="tau_max[3]" valueReference="112" description="Thrust limit |tau| &lt;= tau_max (0: no limit), heave force Z" causality="parameter" variability="fixed">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="tau_max[4]" valueReference="113" description="Thrust limit |tau| &lt;= tau_max (0: no limit), roll moment K" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="tau_max[5]" valueReference="114" description="Thrust limit |tau| &lt;= tau_max (0: no limit), pitch moment M" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="tau_max[6]" valueReference="115" description="Thrust limit |tau| &lt;= tau_max (0: no limit), yaw moment N" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="tau_d_hat[1]" valueReference="116" description="Disturbance estimate fed forward (0: disturbance unknown), surge force X" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="tau_d_hat[2]" valueReference="117" description="Disturbance estimate fed forward (0: disturbance unknown), sway force Y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="tau_d_hat[3]" valueReference="118" description="Disturbance estimate fed forward (0: disturbance unknown), heave force Z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="tau_d_hat[4]" valueReference="119" description="Disturbance estimate fed forward (0: disturbance unknown), roll moment K" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="tau_d_hat[5]" valueReference="120" description="Disturbance estimate fed forward (0: disturbance unknown), pitch moment M" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="tau_d_hat[6]" valueReference="121" description="Disturbance estimate fed forward (0: disturbance unknown), yaw moment N" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="Lambda[1]" valueReference="122" description="Sliding-surface gain Lambda, north" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="Lambda[2]" valueReference="123" description="Sliding-surface gain Lambda, east" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="Lambda[3]" valueReference="124" description="Sliding-surface gain Lambda, down" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="Lambda[4]" valueReference="125" description="Sliding-surface gain Lambda, roll" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="Lambda[5]" valueReference="126" description="Sliding-surface gain Lambda, pitch" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="Lambda[6]" valueReference="127" description="Sliding-surface gain Lambda, yaw" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="epsilon[1]" valueReference="128" description="Constant reaching rate epsilon, north" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="epsilon[2]" valueReference="129" description="Constant reaching rate epsilon, east" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="epsilon[3]" valueReference="130" description="Constant reaching rate epsilon, down" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="epsilon[4]" valueReference="131" description="Constant reaching rate epsilon, roll" causality="parameter" variability="fixed">
      <Real unit="rad/s2" displayUnit="deg/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="epsilon[5]" valueReference="132" description="Constant reaching rate epsilon, pitch" causality="parameter" variability="fixed">
      <Real unit="rad/s2" displayUnit="deg/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="epsilon[6]" valueReference="133" description="Constant reaching rate epsilon, yaw" causality="parameter" variability="fixed">
      <Real unit="rad/s2" displayUnit="deg/s2" start="2.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="k[1]" valueReference="134" description="Exponential reaching rate k, north" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="k[2]" valueReference="135" description="Exponential reaching rate k, east" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="k[3]" valueReference="136" description="Exponential reaching rate k, down" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="k[4]" valueReference="137" description="Exponential reaching rate k, roll" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="k[5]" valueReference="138" description="Exponential reaching rate k, pitch" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="k[6]" valueReference="139" description="Exponential reaching rate k, yaw" causality="parameter" variability="fixed">
      <Real unit="1/s" start="3" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="Delta" valueReference="140" description="Boundary-layer width Delta of sat(S/Delta)" causality="parameter" variability="fixed">
      <Real start="1" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="integral" valueReference="141" description="Integral action on the tracking error (docs/model.md E14)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="K_I[1]" valueReference="142" description="Integral gain K_I, north position x" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="K_I[2]" valueReference="143" description="Integral gain K_I, east position y" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="K_I[3]" valueReference="144" description="Integral gain K_I, down position z" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="K_I[4]" valueReference="145" description="Integral gain K_I, roll angle phi" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="K_I[5]" valueReference="146" description="Integral gain K_I, pitch angle theta" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="K_I[6]" valueReference="147" description="Integral gain K_I, yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="25" min="0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="integral.limit[1]" valueReference="148" description="Integrator limit |z| &lt;= limit (0: none), north position error" causality="parameter" variability="fixed">
      <Real unit="m.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="integral.limit[2]" valueReference="149" description="Integrator limit |z| &lt;= limit (0: none), east position error" causality="parameter" variability="fixed">
      <Real unit="m.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="integral.limit[3]" valueReference="150" description="Integrator limit |z| &lt;= limit (0: none), down position error" causality="parameter" variability="fixed">
      <Real unit="m.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="integral.limit[4]" valueReference="151" description="Integrator limit |z| &lt;= limit (0: none), roll angle error" causality="parameter" variability="fixed">
      <Real unit="rad.s" displayUnit="deg.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="integral.limit[5]" valueReference="152" description="Integrator limit |z| &lt;= limit (0: none), pitch angle error" causality="parameter" variability="fixed">
      <Real unit="rad.s" displayUnit="deg.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="integral.limit[6]" valueReference="153" description="Integrator limit |z| &lt;= limit (0: none), yaw angle error" causality="parameter" variability="fixed">
      <Real unit="rad.s" displayUnit="deg.s" start="0" min="0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="integral.anti_windup" valueReference="154" description="Hold z where integrating would grow |z| while the command is limited (E14)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="alpha" valueReference="155" description="Fraction of tau the thrusters produce (their scale; 1: all of it), for the anti-windup" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="integral.z[1]" valueReference="156" description="Integral of the tracking error z, north position error" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s" nominal="1"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="integral.z[2]" valueReference="157" description="Integral of the tracking error z, east position error" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s" nominal="1"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="integral.z[3]" valueReference="158" description="Integral of the tracking error z, down position error" causality="output" variability="continuous" initial="calculated">
      <Real unit="m.s" nominal="1"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="integral.z[4]" valueReference="159" description="Integral of the tracking error z, roll angle error" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad.s" displayUnit="deg.s" nominal="1"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="integral.z[5]" valueReference="160" description="Integral of the tracking error z, pitch angle error" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad.s" displayUnit="deg.s" nominal="1"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="integral.z[6]" valueReference="161" description="Integral of the tracking error z, yaw angle error" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad.s" displayUnit="deg.s" nominal="1"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="integral.z_dot[1]" valueReference="162" description="Rate of z, north position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" derivative="157"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="integral.z_dot[2]" valueReference="163" description="Rate of z, east position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" derivative="158"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="integral.z_dot[3]" valueReference="164" description="Rate of z, down position z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" derivative="159"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="integral.z_dot[4]" valueReference="165" description="Rate of z, roll angle phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" derivative="160"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="integral.z_dot[5]" valueReference="166" description="Rate of z, pitch angle theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" derivative="161"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="integral.z_dot[6]" valueReference="167" description="Rate of z, yaw angle psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" derivative="162"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 117 118 119 120 121 122 156 157 158 159 160 161 162" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
