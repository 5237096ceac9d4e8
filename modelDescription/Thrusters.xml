<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Thrusters"
  guid="{18b233e0-d9bc-5b7c-9e99-a600eda2dd2f}"
  description="Eight T200 thrusters of a BlueROV2 Heavy: allocation, limits and lag (docs/actuators.md E11, E12)"
  generationTool="fmu-shell 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="1">
  <ModelExchange
    modelIdentifier="Thrusters"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <CoSimulation
    modelIdentifier="Thrusters"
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
    <Unit name="m">
      <BaseUnit m="1"/>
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
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="tau_cmd[1]" valueReference="0" description="Requested force and moment in the body frame, surge force X" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tau_cmd[2]" valueReference="1" description="Requested force and moment in the body frame, sway force Y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="tau_cmd[3]" valueReference="2" description="Requested force and moment in the body frame, heave force Z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tau_cmd[4]" valueReference="3" description="Requested force and moment in the body frame, roll moment K" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="tau_cmd[5]" valueReference="4" description="Requested force and moment in the body frame, pitch moment M" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="tau_cmd[6]" valueReference="5" description="Requested force and moment in the body frame, yaw moment N" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="tau[1]" valueReference="6" description="Force and moment the thrusters produce, B f, surge force X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="tau[2]" valueReference="7" description="Force and moment the thrusters produce, B f, sway force Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="tau[3]" valueReference="8" description="Force and moment the thrusters produce, B f, heave force Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="tau[4]" valueReference="9" description="Force and moment the thrusters produce, B f, roll moment K" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="tau[5]" valueReference="10" description="Force and moment the thrusters produce, B f, pitch moment M" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="tau[6]" valueReference="11" description="Force and moment the thrusters produce, B f, yaw moment N" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="thrust[1]" valueReference="12" description="Thrust of thruster 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="thrust[2]" valueReference="13" description="Thrust of thruster 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="thrust[3]" valueReference="14" description="Thrust of thruster 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="thrust[4]" valueReference="15" description="Thrust of thruster 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="thrust[5]" valueReference="16" description="Thrust of thruster 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="thrust[6]" valueReference="17" description="Thrust of thruster 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="thrust[7]" valueReference="18" description="Thrust of thruster 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="thrust[8]" valueReference="19" description="Thrust of thruster 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="saturated" valueReference="20" description="Any thruster&apos;s command at its limit (in model exchange: at the last event)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="scale" valueReference="21" description="alpha: the fraction of tau_cmd commanded (1 when producible)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="lag.x[1]" valueReference="22" description="Lag state 1 of thruster 1" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="lag.x[2]" valueReference="23" description="Lag state 2 of thruster 1" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="lag.x[3]" valueReference="24" description="Lag state 3 of thruster 1" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="lag.x[4]" valueReference="25" description="Lag state 1 of thruster 2" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="lag.x[5]" valueReference="26" description="Lag state 2 of thruster 2" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="lag.x[6]" valueReference="27" description="Lag state 3 of thruster 2" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="lag.x[7]" valueReference="28" description="Lag state 1 of thruster 3" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="lag.x[8]" valueReference="29" description="Lag state 2 of thruster 3" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="lag.x[9]" valueReference="30" description="Lag state 3 of thruster 3" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="lag.x[10]" valueReference="31" description="Lag state 1 of thruster 4" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="lag.x[11]" valueReference="32" description="Lag state 2 of thruster 4" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="lag.x[12]" valueReference="33" description="Lag state 3 of thruster 4" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="lag.x[13]" valueReference="34" description="Lag state 1 of thruster 5" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="lag.x[14]" valueReference="35" description="Lag state 2 of thruster 5" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="lag.x[15]" valueReference="36" description="Lag state 3 of thruster 5" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="lag.x[16]" valueReference="37" description="Lag state 1 of thruster 6" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="lag.x[17]" valueReference="38" description="Lag state 2 of thruster 6" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="lag.x[18]" valueReference="39" description="Lag state 3 of thruster 6" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="lag.x[19]" valueReference="40" description="Lag state 1 of thruster 7" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="lag.x[20]" valueReference="41" description="Lag state 2 of thruster 7" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="lag.x[21]" valueReference="42" description="Lag state 3 of thruster 7" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="lag.x[22]" valueReference="43" description="Lag state 1 of thruster 8" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="lag.x[23]" valueReference="44" description="Lag state 2 of thruster 8" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="lag.x[24]" valueReference="45" description="Lag state 3 of thruster 8" causality="output" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="lag.x_dot[1]" valueReference="46" description="Rate of lag.x[1]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="23"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="lag.x_dot[2]" valueReference="47" description="Rate of lag.x[2]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="24"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="lag.x_dot[3]" valueReference="48" description="Rate of lag.x[3]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="25"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="lag.x_dot[4]" valueReference="49" description="Rate of lag.x[4]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="26"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="lag.x_dot[5]" valueReference="50" description="Rate of lag.x[5]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="27"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="lag.x_dot[6]" valueReference="51" description="Rate of lag.x[6]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="28"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="lag.x_dot[7]" valueReference="52" description="Rate of lag.x[7]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="29"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="lag.x_dot[8]" valueReference="53" description="Rate of lag.x[8]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="30"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="lag.x_dot[9]" valueReference="54" description="Rate of lag.x[9]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="31"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="lag.x_dot[10]" valueReference="55" description="Rate of lag.x[10]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="32"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="lag.x_dot[11]" valueReference="56" description="Rate of lag.x[11]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="33"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="lag.x_dot[12]" valueReference="57" description="Rate of lag.x[12]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="34"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="lag.x_dot[13]" valueReference="58" description="Rate of lag.x[13]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="35"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="lag.x_dot[14]" valueReference="59" description="Rate of lag.x[14]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="36"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="lag.x_dot[15]" valueReference="60" description="Rate of lag.x[15]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="37"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="lag.x_dot[16]" valueReference="61" description="Rate of lag.x[16]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="38"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="lag.x_dot[17]" valueReference="62" description="Rate of lag.x[17]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="39"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="lag.x_dot[18]" valueReference="63" description="Rate of lag.x[18]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="40"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="lag.x_dot[19]" valueReference="64" description="Rate of lag.x[19]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="41"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="lag.x_dot[20]" valueReference="65" description="Rate of lag.x[20]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="42"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="lag.x_dot[21]" valueReference="66" description="Rate of lag.x[21]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="43"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="lag.x_dot[22]" valueReference="67" description="Rate of lag.x[22]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="44"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="lag.x_dot[23]" valueReference="68" description="Rate of lag.x[23]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="45"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="lag.x_dot[24]" valueReference="69" description="Rate of lag.x[24]" causality="output" variability="continuous" initial="calculated">
      <Real derivative="46"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="thruster1.r[1]" valueReference="70" description="Position, body frame of thruster 1, x" causality="parameter" variability="fixed">
      <Real unit="m" start="0.156"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="thruster1.r[2]" valueReference="71" description="Position, body frame of thruster 1, y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="thruster1.r[3]" valueReference="72" description="Position, body frame of thruster 1, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="thruster2.r[1]" valueReference="73" description="Position, body frame of thruster 2, x" causality="parameter" variability="fixed">
      <Real unit="m" start="0.156"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="thruster2.r[2]" valueReference="74" description="Position, body frame of thruster 2, y" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.111"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="thruster2.r[3]" valueReference="75" description="Position, body frame of thruster 2, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="thruster3.r[1]" valueReference="76" description="Position, body frame of thruster 3, x" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.156"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="thruster3.r[2]" valueReference="77" description="Position, body frame of thruster 3, y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="thruster3.r[3]" valueReference="78" description="Position, body frame of thruster 3, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="thruster4.r[1]" valueReference="79" description="Position, body frame of thruster 4, x" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.156"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="thruster4.r[2]" valueReference="80" description="Position, body frame of thruster 4, y" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.111"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="thruster4.r[3]" valueReference="81" description="Position, body frame of thruster 4, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0.085"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="thruster5.r[1]" valueReference="82" description="Position, body frame of thruster 5, x" causality="parameter" variability="fixed">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="thruster5.r[2]" valueReference="83" description="Position, body frame of thruster 5, y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.218"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="thruster5.r[3]" valueReference="84" description="Position, body frame of thruster 5, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="thruster6.r[1]" valueReference="85" description="Position, body frame of thruster 6, x" causality="parameter" variability="fixed">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="thruster6.r[2]" valueReference="86" description="Position, body frame of thruster 6, y" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.218"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="thruster6.r[3]" valueReference="87" description="Position, body frame of thruster 6, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="thruster7.r[1]" valueReference="88" description="Position, body frame of thruster 7, x" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.12"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="thruster7.r[2]" valueReference="89" description="Position, body frame of thruster 7, y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.218"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="thruster7.r[3]" valueReference="90" description="Position, body frame of thruster 7, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="thruster8.r[1]" valueReference="91" description="Position, body frame of thruster 8, x" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.12"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="thruster8.r[2]" valueReference="92" description="Position, body frame of thruster 8, y" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.218"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="thruster8.r[3]" valueReference="93" description="Position, body frame of thruster 8, z" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="thruster1.d[1]" valueReference="94" description="Thrust direction (normalised) of thruster 1, x" causality="parameter" variability="fixed">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="thruster1.d[2]" valueReference="95" description="Thrust direction (normalised) of thruster 1, y" causality="parameter" variability="fixed">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="thruster1.d[3]" valueReference="96" description="Thrust direction (normalised) of thruster 1, z" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="thruster2.d[1]" valueReference="97" description="Thrust direction (normalised) of thruster 2, x" causality="parameter" variability="fixed">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="thruster2.d[2]" valueReference="98" description="Thrust direction (normalised) of thruster 2, y" causality="parameter" variability="fixed">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="thruster2.d[3]" valueReference="99" description="Thrust direction (normalised) of thruster 2, z" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="thruster3.d[1]" valueReference="100" description="Thrust direction (normalised) of thruster 3, x" causality="parameter" variability="fixed">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="thruster3.d[2]" valueReference="101" description="Thrust direction (normalised) of thruster 3, y" causality="parameter" variability="fixed">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="thruster3.d[3]" valueReference="102" description="Thrust direction (normalised) of thruster 3, z" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="thruster4.d[1]" valueReference="103" description="Thrust direction (normalised) of thruster 4, x" causality="parameter" variability="fixed">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="thruster4.d[2]" valueReference="104" description="Thrust direction (normalised) of thruster 4, y" causality="parameter" variability="fixed">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="thruster4.d[3]" valueReference="105" description="Thrust direction (normalised) of thruster 4, z" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="thruster5.d[1]" valueReference="106" description="Thrust direction (normalised) of thruster 5, x" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="thruster5.d[2]" valueReference="107" description="Thrust direction (normalised) of thruster 5, y" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="thruster5.d[3]" valueReference="108" description="Thrust direction (normalised) of thruster 5, z" causality="parameter" variability="fixed">
      <Real start="-1"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="thruster6.d[1]" valueReference="109" description="Thrust direction (normalised) of thruster 6, x" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="thruster6.d[2]" valueReference="110" description="Thrust direction (normalised) of thruster 6, y" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="thruster6.d[3]" valueReference="111" description="Thrust direction (normalised) of thruster 6, z" causality="parameter" variability="fixed">
      <Real start="-1"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="thruster7.d[1]" valueReference="112" description="Thrust direction (normalised) of thruster 7, x" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="thruster7.d[2]" valueReference="113" description="Thrust direction (normalised) of thruster 7, y" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="thruster7.d[3]" valueReference="114" description="Thrust direction (normalised) of thruster 7, z" causality="parameter" variability="fixed">
      <Real start="-1"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="thruster8.d[1]" valueReference="115" description="Thrust direction (normalised) of thruster 8, x" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="thruster8.d[2]" valueReference="116" description="Thrust direction (normalised) of thruster 8, y" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="thruster8.d[3]" valueReference="117" description="Thrust direction (normalised) of thruster 8, z" causality="parameter" variability="fixed">
      <Real start="-1"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="thrust_max" valueReference="118" description="Forward limit" causality="parameter" variability="fixed">
      <Real unit="N" start="51.5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="thrust_min" valueReference="119" description="Reverse limit, &lt;= 0" causality="parameter" variability="fixed">
      <Real unit="N" start="-39.9"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="dynamics" valueReference="120" description="How each thrust follows its command (1 = none, 2 = first_order, 3 = von_benzon)" causality="parameter" variability="fixed">
      <Integer start="2" min="1" max="3"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="time_constant" valueReference="121" description="T of first_order" causality="parameter" variability="fixed">
      <Real unit="s" start="0.02" min="2.2250738585072014e-308"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="47" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
