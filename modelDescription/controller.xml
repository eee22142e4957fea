<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Exoskeleton impedance controller" guid="{b633562e-9aa0-849f-9c75-5edc57855cba}" description="Phase-dependent impedance control of hips, knees and ankles: coupled leg oscillators, periodic monotone pchip curves, tau = -[k (theta - theta_ref) + b (dtheta - dtheta_ref)]" generationTool="exo-gait fmi-export" variableNamingConvention="structured" numberOfEventIndicators="0">

  <CoSimulation modelIdentifier="controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Debug: life-cycle transitions (instantiate, initialise, terminate, reset, FMU states)"/>
    <Category name="logCalls" description="Debug: one message per fmi2DoStep (time and step size); verbose"/>
    <Category name="logStatusWarning" description="Warnings (always reported)"/>
    <Category name="logStatusDiscard" description="Discarded steps (always reported)"/>
    <Category name="logStatusError" description="Errors: misuse of the API or model failures (always reported)"/>
    <Category name="logStatusFatal" description="Fatal errors: a panic inside the model (always reported)"/>
    <Category name="logAll" description="Shorthand that switches every debug category"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="hip.theta_ref.phase[1]" valueReference="0" description="hip: gait phase of reference angle knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.37699111843077515"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="hip.theta_ref.phase[2]" valueReference="1" description="hip: gait phase of reference angle knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.3929200658769765"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="hip.theta_ref.phase[3]" valueReference="2" description="hip: gait phase of reference angle knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.5185837720205684"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="hip.theta_ref.phase[4]" valueReference="3" description="hip: gait phase of reference angle knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.026548245743669"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="hip.theta_ref.value[1]" valueReference="4" description="hip: reference angle at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.38" max="0.74" start="0.19774580425095753"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="hip.theta_ref.value[2]" valueReference="5" description="hip: reference angle at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.38" max="0.74" start="-0.10803588069844901"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="hip.theta_ref.value[3]" valueReference="6" description="hip: reference angle at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.38" max="0.74" start="-0.10210176124166827"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="hip.theta_ref.value[4]" valueReference="7" description="hip: reference angle at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.38" max="0.74" start="0.3815289744859604"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="hip.stiffness.phase[1]" valueReference="8" description="hip: gait phase of stiffness knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="hip.stiffness.phase[2]" valueReference="9" description="hip: gait phase of stiffness knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="hip.stiffness.phase[3]" valueReference="10" description="hip: gait phase of stiffness knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="hip.stiffness.phase[4]" valueReference="11" description="hip: gait phase of stiffness knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="hip.stiffness.value[1]" valueReference="12" description="hip: stiffness at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="120.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="hip.stiffness.value[2]" valueReference="13" description="hip: stiffness at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="hip.stiffness.value[3]" valueReference="14" description="hip: stiffness at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="hip.stiffness.value[4]" valueReference="15" description="hip: stiffness at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="hip.damping.phase[1]" valueReference="16" description="hip: gait phase of damping knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="hip.damping.phase[2]" valueReference="17" description="hip: gait phase of damping knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="hip.damping.phase[3]" valueReference="18" description="hip: gait phase of damping knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="hip.damping.phase[4]" valueReference="19" description="hip: gait phase of damping knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="hip.damping.value[1]" valueReference="20" description="hip: damping at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="hip.damping.value[2]" valueReference="21" description="hip: damping at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="hip.damping.value[3]" valueReference="22" description="hip: damping at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="hip.damping.value[4]" valueReference="23" description="hip: damping at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="knee.theta_ref.phase[1]" valueReference="24" description="knee: gait phase of reference angle knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.6283185307179586"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="knee.theta_ref.phase[2]" valueReference="25" description="knee: gait phase of reference angle knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="2.6389378290154264"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="knee.theta_ref.phase[3]" valueReference="26" description="knee: gait phase of reference angle knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="4.523893421169302"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="knee.theta_ref.phase[4]" valueReference="27" description="knee: gait phase of reference angle knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="6.157521601035994"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="knee.theta_ref.value[1]" valueReference="28" description="knee: reference angle at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.21" max="0.1" start="-0.2537708732399755"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="knee.theta_ref.value[2]" valueReference="29" description="knee: reference angle at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.21" max="0.1" start="-0.13334315485236678"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="knee.theta_ref.value[3]" valueReference="30" description="knee: reference angle at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.21" max="0.1" start="-1.0435323597674095"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="knee.theta_ref.value[4]" valueReference="31" description="knee: reference angle at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.21" max="0.1" start="0.014835298641951801"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="knee.stiffness.phase[1]" valueReference="32" description="knee: gait phase of stiffness knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="knee.stiffness.phase[2]" valueReference="33" description="knee: gait phase of stiffness knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="knee.stiffness.phase[3]" valueReference="34" description="knee: gait phase of stiffness knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="knee.stiffness.phase[4]" valueReference="35" description="knee: gait phase of stiffness knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="knee.stiffness.value[1]" valueReference="36" description="knee: stiffness at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="knee.stiffness.value[2]" valueReference="37" description="knee: stiffness at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="knee.stiffness.value[3]" valueReference="38" description="knee: stiffness at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="knee.stiffness.value[4]" valueReference="39" description="knee: stiffness at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="knee.damping.phase[1]" valueReference="40" description="knee: gait phase of damping knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="knee.damping.phase[2]" valueReference="41" description="knee: gait phase of damping knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="knee.damping.phase[3]" valueReference="42" description="knee: gait phase of damping knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="knee.damping.phase[4]" valueReference="43" description="knee: gait phase of damping knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="knee.damping.value[1]" valueReference="44" description="knee: damping at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="knee.damping.value[2]" valueReference="45" description="knee: damping at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="knee.damping.value[3]" valueReference="46" description="knee: damping at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="knee.damping.value[4]" valueReference="47" description="knee: damping at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="ankle.theta_ref.phase[1]" valueReference="48" description="ankle: gait phase of reference angle knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.12566370614359174"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="ankle.theta_ref.phase[2]" valueReference="49" description="ankle: gait phase of reference angle knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="2.8902652413026093"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ankle.theta_ref.phase[3]" valueReference="50" description="ankle: gait phase of reference angle knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.895574890451343"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ankle.theta_ref.phase[4]" valueReference="51" description="ankle: gait phase of reference angle knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.906194188748811"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="ankle.theta_ref.value[1]" valueReference="52" description="ankle: reference angle at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.84" max="0.39" start="-0.06841690667817771"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="ankle.theta_ref.value[2]" valueReference="53" description="ankle: reference angle at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.84" max="0.39" start="0.1349139511791617"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="ankle.theta_ref.value[3]" valueReference="54" description="ankle: reference angle at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.84" max="0.39" start="-0.4263839362622147"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ankle.theta_ref.value[4]" valueReference="55" description="ankle: reference angle at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.84" max="0.39" start="0.05061454830783556"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="ankle.stiffness.phase[1]" valueReference="56" description="ankle: gait phase of stiffness knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="ankle.stiffness.phase[2]" valueReference="57" description="ankle: gait phase of stiffness knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ankle.stiffness.phase[3]" valueReference="58" description="ankle: gait phase of stiffness knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ankle.stiffness.phase[4]" valueReference="59" description="ankle: gait phase of stiffness knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="ankle.stiffness.value[1]" valueReference="60" description="ankle: stiffness at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="120.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="ankle.stiffness.value[2]" valueReference="61" description="ankle: stiffness at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="ankle.stiffness.value[3]" valueReference="62" description="ankle: stiffness at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="ankle.stiffness.value[4]" valueReference="63" description="ankle: stiffness at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="80.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="ankle.damping.phase[1]" valueReference="64" description="ankle: gait phase of damping knot 1 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="ankle.damping.phase[2]" valueReference="65" description="ankle: gait phase of damping knot 2 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538756"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="ankle.damping.phase[3]" valueReference="66" description="ankle: gait phase of damping knot 3 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.7699111843077513"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="ankle.damping.phase[4]" valueReference="67" description="ankle: gait phase of damping knot 4 (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="5.340707511102648"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="ankle.damping.value[1]" valueReference="68" description="ankle: damping at knot 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="ankle.damping.value[2]" valueReference="69" description="ankle: damping at knot 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="ankle.damping.value[3]" valueReference="70" description="ankle: damping at knot 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="ankle.damping.value[4]" valueReference="71" description="ankle: damping at knot 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="cpg.frequency" valueReference="72" description="intrinsic gait frequency f of both leg oscillators (omega = 2 pi f)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="cpg.coupling" valueReference="73" description="coupling gain K locking the legs half a cycle apart (difference relaxes at rate 2K)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="cpg.convergence" valueReference="74" description="convergence factor c of the reference filters (Eq. 6): start-up decays as exp(-c t)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="cpg.phase_l0" valueReference="75" description="initial gait phase of the left leg (0 = heel strike)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="cpg.phase_r0" valueReference="76" description="initial gait phase of the right leg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="hip.theta_ref0" valueReference="77" description="initial reference angle of both hips (standing posture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.38" max="0.74" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="hip.stiffness0" valueReference="78" description="initial stiffness of both hips" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="hip.damping0" valueReference="79" description="initial damping of both hips" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="knee.theta_ref0" valueReference="80" description="initial reference angle of both knees (standing posture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.21" max="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="knee.stiffness0" valueReference="81" description="initial stiffness of both knees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="knee.damping0" valueReference="82" description="initial damping of both knees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="ankle.theta_ref0" valueReference="83" description="initial reference angle of both ankles (standing posture)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-0.84" max="0.39" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="ankle.stiffness0" valueReference="84" description="initial stiffness of both ankles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="400.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="ankle.damping0" valueReference="85" description="initial damping of both ankles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="40.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="solver.method" valueReference="0" description="0: closed-form flow of the CPG and filters (exact for any step); 1: fixed-step RK4" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="solver.step" valueReference="86" description="largest internal step of RK4 (solver.method = 1); communication steps are sub-stepped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="hip_l.angle" valueReference="87" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="knee_l.angle" valueReference="88" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="ankle_l.angle" valueReference="89" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="hip_r.angle" valueReference="90" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="knee_r.angle" valueReference="91" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="ankle_r.angle" valueReference="92" description="joint angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="hip_l.velocity" valueReference="93" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="knee_l.velocity" valueReference="94" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="ankle_l.velocity" valueReference="95" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="hip_r.velocity" valueReference="96" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="knee_r.velocity" valueReference="97" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="ankle_r.velocity" valueReference="98" description="joint angular velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="hip_l.torque" valueReference="99" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="knee_l.torque" valueReference="100" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="ankle_l.torque" valueReference="101" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="hip_r.torque" valueReference="102" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="knee_r.torque" valueReference="103" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="ankle_r.torque" valueReference="104" description="exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="hip_l.theta_ref" valueReference="105" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="hip_l.theta_ref_rate" valueReference="106" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="hip_l.stiffness" valueReference="107" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="hip_l.damping" valueReference="108" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="knee_l.theta_ref" valueReference="109" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="knee_l.theta_ref_rate" valueReference="110" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="knee_l.stiffness" valueReference="111" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="knee_l.damping" valueReference="112" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="ankle_l.theta_ref" valueReference="113" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="ankle_l.theta_ref_rate" valueReference="114" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="ankle_l.stiffness" valueReference="115" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="ankle_l.damping" valueReference="116" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="hip_r.theta_ref" valueReference="117" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="hip_r.theta_ref_rate" valueReference="118" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="hip_r.stiffness" valueReference="119" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="hip_r.damping" valueReference="120" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="knee_r.theta_ref" valueReference="121" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="knee_r.theta_ref_rate" valueReference="122" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="knee_r.stiffness" valueReference="123" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="knee_r.damping" valueReference="124" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="ankle_r.theta_ref" valueReference="125" description="filtered reference angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="ankle_r.theta_ref_rate" valueReference="126" description="reference angular velocity (right-hand side of Eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="ankle_r.stiffness" valueReference="127" description="filtered stiffness, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="ankle_r.damping" valueReference="128" description="filtered damping, never negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="phase_l" valueReference="129" description="gait phase of the left leg in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="phase_r" valueReference="130" description="gait phase of the right leg in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="grf_l.y" valueReference="131" description="vertical load on the left foot (the body&apos;s output of the same name), held over the step; read only with a feedback gain set" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="grf_r.y" valueReference="132" description="vertical load on the right foot (the body&apos;s output of the same name), held over the step; read only with a feedback gain set" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="cpg.reset.gain" valueReference="133" description="phase resetting: at a heel strike the leg&apos;s phase moves by gain * wrap(cpg.reset.phase - phase); 0 = off, 1 = full reset" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="cpg.reset.phase" valueReference="134" description="the phase a leg&apos;s heel strike is meant to come at (0 = heel strike of the curves)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="cpg.adapt.gain" valueReference="135" description="adaptive frequency (Righetti et al. 2006): epsilon of dphi = omega - eps F sin(phi - cpg.adapt.phase), domega = -eps F sin(...), F the leg&apos;s load share minus 1/2; 0 = off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="cpg.adapt.phase" valueReference="136" description="the phase of a leg at which its share of the load is meant to peak (mid-stance)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="6.283185307179586" start="1.8849555921538759"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="cpg.adapt.frequency_min" valueReference="137" description="lower bound of the adapted frequency; with a feedback gain set cpg.frequency must lie within the bounds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.1" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="cpg.adapt.frequency_max" valueReference="138" description="upper bound of the adapted frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.1" max="10.0" start="1.3"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="cpg.load_threshold" valueReference="139" description="a foot with at least this load is loaded, an upward crossing a heel strike (re-armed half a cycle later once unloaded); must be &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="cpg.frequency_now" valueReference="140" description="the CPG&apos;s present intrinsic frequency: adapted with cpg.adapt.gain &gt; 0, else cpg.frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="cpg.heel_strikes" valueReference="141" description="heel strikes the closed loop has counted, both legs (0 with both feedback gains 0)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="101" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="89 90 91 92 93 94 95 96 97 98 99 100 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 133 134 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 135 136 137 138 139 140 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
