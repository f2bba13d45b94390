<?xml version="1.0" encoding="UTF-8"?>
<!-- The interface of the Bridge FMU (fmu_src/bridge). Defaults: a 25 m single-track high-speed span,
     first vertical frequency 3.61 Hz (see BRIDGE_DEFAULTS in the script for how they were chosen).
     Written by fmu_src/tools/gen_partner_md.py: edit the script, not this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="Bridge" guid="{e6852a6a-ac4a-4284-9c5a-b74a1607198d}"
  description="Simply supported Euler-Bernoulli railway bridge bending vertically and laterally under up to 64 moving loads: modal superposition of sine modes, each integrated exactly for a load linear over the step"
  author="railfmu developers" version="0.1.0" license="MIT" generationTool="railfmu" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Bridge" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="fmu_core.c"/>
      <File name="fmi2_cs.c"/>
      <File name="model.c"/>
      <File name="bridge_beam.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time"><Real quantity="time" unit="s"/></SimpleType>
    <SimpleType name="Length"><Real quantity="length" unit="m"/></SimpleType>
    <SimpleType name="Velocity"><Real quantity="velocity" unit="m/s"/></SimpleType>
    <SimpleType name="Acceleration"><Real quantity="acceleration" unit="m/s2"/></SimpleType>
    <SimpleType name="Force"><Real quantity="force" unit="N"/></SimpleType>
    <SimpleType name="BendingStiffness"><Real quantity="bendingStiffness" unit="N.m2"/></SimpleType>
    <SimpleType name="MassPerLength"><Real quantity="massPerLength" unit="kg/m"/></SimpleType>
    <SimpleType name="Factor"><Real quantity="factor" unit="1"/></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: invalid arguments and parameters, calling sequence"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logEvents" description="loads entering and leaving the span"/>
    <Category name="logAll" description="everything, including calls"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="L" valueReference="1" causality="parameter" variability="fixed" description="span between the supports">
      <Real declaredType="Length" start="25.0" min="0.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="EI_z" valueReference="2" causality="parameter" variability="fixed" description="vertical bending stiffness">
      <Real declaredType="BendingStiffness" start="31000000000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="EI_y" valueReference="3" causality="parameter" variability="fixed" description="lateral bending stiffness">
      <Real declaredType="BendingStiffness" start="300000000000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="m" valueReference="4" causality="parameter" variability="fixed" description="mass per unit length (deck, ballast, track)">
      <Real declaredType="MassPerLength" start="15000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="zeta" valueReference="5" causality="parameter" variability="fixed" description="modal damping ratio, every mode, both directions">
      <Real declaredType="Factor" start="0.01" min="0.0" max="0.99"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="nModes" valueReference="6" causality="parameter" variability="fixed" description="sine modes per bending direction">
      <Integer start="3" min="1" max="50"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="v" valueReference="7" causality="parameter" variability="tunable" description="speed of the loads along the span: positions are advanced at v within a step, and rail rates include v times the slope">
      <Real declaredType="Velocity" displayUnit="km/h" start="69.44444444444444" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="load[1].x" valueReference="8" causality="input" variability="continuous" description="position of load 1 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="load[1].Fz" valueReference="9" causality="input" variability="continuous" description="vertical force of load 1 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="load[1].Fy" valueReference="10" causality="input" variability="continuous" description="lateral force of load 1 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="load[2].x" valueReference="11" causality="input" variability="continuous" description="position of load 2 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="load[2].Fz" valueReference="12" causality="input" variability="continuous" description="vertical force of load 2 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="load[2].Fy" valueReference="13" causality="input" variability="continuous" description="lateral force of load 2 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="load[3].x" valueReference="14" causality="input" variability="continuous" description="position of load 3 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="load[3].Fz" valueReference="15" causality="input" variability="continuous" description="vertical force of load 3 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="load[3].Fy" valueReference="16" causality="input" variability="continuous" description="lateral force of load 3 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="load[4].x" valueReference="17" causality="input" variability="continuous" description="position of load 4 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="load[4].Fz" valueReference="18" causality="input" variability="continuous" description="vertical force of load 4 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="load[4].Fy" valueReference="19" causality="input" variability="continuous" description="lateral force of load 4 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="load[5].x" valueReference="20" causality="input" variability="continuous" description="position of load 5 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="load[5].Fz" valueReference="21" causality="input" variability="continuous" description="vertical force of load 5 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="load[5].Fy" valueReference="22" causality="input" variability="continuous" description="lateral force of load 5 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="load[6].x" valueReference="23" causality="input" variability="continuous" description="position of load 6 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="load[6].Fz" valueReference="24" causality="input" variability="continuous" description="vertical force of load 6 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="load[6].Fy" valueReference="25" causality="input" variability="continuous" description="lateral force of load 6 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="load[7].x" valueReference="26" causality="input" variability="continuous" description="position of load 7 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="load[7].Fz" valueReference="27" causality="input" variability="continuous" description="vertical force of load 7 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="load[7].Fy" valueReference="28" causality="input" variability="continuous" description="lateral force of load 7 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="load[8].x" valueReference="29" causality="input" variability="continuous" description="position of load 8 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="load[8].Fz" valueReference="30" causality="input" variability="continuous" description="vertical force of load 8 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="load[8].Fy" valueReference="31" causality="input" variability="continuous" description="lateral force of load 8 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="load[9].x" valueReference="32" causality="input" variability="continuous" description="position of load 9 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="load[9].Fz" valueReference="33" causality="input" variability="continuous" description="vertical force of load 9 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="load[9].Fy" valueReference="34" causality="input" variability="continuous" description="lateral force of load 9 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="load[10].x" valueReference="35" causality="input" variability="continuous" description="position of load 10 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="load[10].Fz" valueReference="36" causality="input" variability="continuous" description="vertical force of load 10 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="load[10].Fy" valueReference="37" causality="input" variability="continuous" description="lateral force of load 10 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="load[11].x" valueReference="38" causality="input" variability="continuous" description="position of load 11 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="load[11].Fz" valueReference="39" causality="input" variability="continuous" description="vertical force of load 11 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="load[11].Fy" valueReference="40" causality="input" variability="continuous" description="lateral force of load 11 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="load[12].x" valueReference="41" causality="input" variability="continuous" description="position of load 12 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="load[12].Fz" valueReference="42" causality="input" variability="continuous" description="vertical force of load 12 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="load[12].Fy" valueReference="43" causality="input" variability="continuous" description="lateral force of load 12 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="load[13].x" valueReference="44" causality="input" variability="continuous" description="position of load 13 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="load[13].Fz" valueReference="45" causality="input" variability="continuous" description="vertical force of load 13 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="load[13].Fy" valueReference="46" causality="input" variability="continuous" description="lateral force of load 13 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="load[14].x" valueReference="47" causality="input" variability="continuous" description="position of load 14 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="load[14].Fz" valueReference="48" causality="input" variability="continuous" description="vertical force of load 14 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="load[14].Fy" valueReference="49" causality="input" variability="continuous" description="lateral force of load 14 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="load[15].x" valueReference="50" causality="input" variability="continuous" description="position of load 15 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="load[15].Fz" valueReference="51" causality="input" variability="continuous" description="vertical force of load 15 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="load[15].Fy" valueReference="52" causality="input" variability="continuous" description="lateral force of load 15 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="load[16].x" valueReference="53" causality="input" variability="continuous" description="position of load 16 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="load[16].Fz" valueReference="54" causality="input" variability="continuous" description="vertical force of load 16 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="load[16].Fy" valueReference="55" causality="input" variability="continuous" description="lateral force of load 16 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="load[17].x" valueReference="56" causality="input" variability="continuous" description="position of load 17 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="load[17].Fz" valueReference="57" causality="input" variability="continuous" description="vertical force of load 17 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="load[17].Fy" valueReference="58" causality="input" variability="continuous" description="lateral force of load 17 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="load[18].x" valueReference="59" causality="input" variability="continuous" description="position of load 18 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="load[18].Fz" valueReference="60" causality="input" variability="continuous" description="vertical force of load 18 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="load[18].Fy" valueReference="61" causality="input" variability="continuous" description="lateral force of load 18 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="load[19].x" valueReference="62" causality="input" variability="continuous" description="position of load 19 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="load[19].Fz" valueReference="63" causality="input" variability="continuous" description="vertical force of load 19 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="load[19].Fy" valueReference="64" causality="input" variability="continuous" description="lateral force of load 19 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="load[20].x" valueReference="65" causality="input" variability="continuous" description="position of load 20 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="load[20].Fz" valueReference="66" causality="input" variability="continuous" description="vertical force of load 20 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="load[20].Fy" valueReference="67" causality="input" variability="continuous" description="lateral force of load 20 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="load[21].x" valueReference="68" causality="input" variability="continuous" description="position of load 21 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="load[21].Fz" valueReference="69" causality="input" variability="continuous" description="vertical force of load 21 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="load[21].Fy" valueReference="70" causality="input" variability="continuous" description="lateral force of load 21 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="load[22].x" valueReference="71" causality="input" variability="continuous" description="position of load 22 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="load[22].Fz" valueReference="72" causality="input" variability="continuous" description="vertical force of load 22 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="load[22].Fy" valueReference="73" causality="input" variability="continuous" description="lateral force of load 22 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="load[23].x" valueReference="74" causality="input" variability="continuous" description="position of load 23 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="load[23].Fz" valueReference="75" causality="input" variability="continuous" description="vertical force of load 23 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="load[23].Fy" valueReference="76" causality="input" variability="continuous" description="lateral force of load 23 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="load[24].x" valueReference="77" causality="input" variability="continuous" description="position of load 24 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="load[24].Fz" valueReference="78" causality="input" variability="continuous" description="vertical force of load 24 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="load[24].Fy" valueReference="79" causality="input" variability="continuous" description="lateral force of load 24 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="load[25].x" valueReference="80" causality="input" variability="continuous" description="position of load 25 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="load[25].Fz" valueReference="81" causality="input" variability="continuous" description="vertical force of load 25 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="load[25].Fy" valueReference="82" causality="input" variability="continuous" description="lateral force of load 25 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="load[26].x" valueReference="83" causality="input" variability="continuous" description="position of load 26 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="load[26].Fz" valueReference="84" causality="input" variability="continuous" description="vertical force of load 26 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="load[26].Fy" valueReference="85" causality="input" variability="continuous" description="lateral force of load 26 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="load[27].x" valueReference="86" causality="input" variability="continuous" description="position of load 27 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="load[27].Fz" valueReference="87" causality="input" variability="continuous" description="vertical force of load 27 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="load[27].Fy" valueReference="88" causality="input" variability="continuous" description="lateral force of load 27 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="load[28].x" valueReference="89" causality="input" variability="continuous" description="position of load 28 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="load[28].Fz" valueReference="90" causality="input" variability="continuous" description="vertical force of load 28 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="load[28].Fy" valueReference="91" causality="input" variability="continuous" description="lateral force of load 28 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="load[29].x" valueReference="92" causality="input" variability="continuous" description="position of load 29 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="load[29].Fz" valueReference="93" causality="input" variability="continuous" description="vertical force of load 29 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="load[29].Fy" valueReference="94" causality="input" variability="continuous" description="lateral force of load 29 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="load[30].x" valueReference="95" causality="input" variability="continuous" description="position of load 30 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="load[30].Fz" valueReference="96" causality="input" variability="continuous" description="vertical force of load 30 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="load[30].Fy" valueReference="97" causality="input" variability="continuous" description="lateral force of load 30 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="load[31].x" valueReference="98" causality="input" variability="continuous" description="position of load 31 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="load[31].Fz" valueReference="99" causality="input" variability="continuous" description="vertical force of load 31 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="load[31].Fy" valueReference="100" causality="input" variability="continuous" description="lateral force of load 31 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="load[32].x" valueReference="101" causality="input" variability="continuous" description="position of load 32 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="load[32].Fz" valueReference="102" causality="input" variability="continuous" description="vertical force of load 32 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="load[32].Fy" valueReference="103" causality="input" variability="continuous" description="lateral force of load 32 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="load[33].x" valueReference="104" causality="input" variability="continuous" description="position of load 33 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="load[33].Fz" valueReference="105" causality="input" variability="continuous" description="vertical force of load 33 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="load[33].Fy" valueReference="106" causality="input" variability="continuous" description="lateral force of load 33 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="load[34].x" valueReference="107" causality="input" variability="continuous" description="position of load 34 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="load[34].Fz" valueReference="108" causality="input" variability="continuous" description="vertical force of load 34 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="load[34].Fy" valueReference="109" causality="input" variability="continuous" description="lateral force of load 34 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="load[35].x" valueReference="110" causality="input" variability="continuous" description="position of load 35 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="load[35].Fz" valueReference="111" causality="input" variability="continuous" description="vertical force of load 35 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="load[35].Fy" valueReference="112" causality="input" variability="continuous" description="lateral force of load 35 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="load[36].x" valueReference="113" causality="input" variability="continuous" description="position of load 36 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="load[36].Fz" valueReference="114" causality="input" variability="continuous" description="vertical force of load 36 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="load[36].Fy" valueReference="115" causality="input" variability="continuous" description="lateral force of load 36 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="load[37].x" valueReference="116" causality="input" variability="continuous" description="position of load 37 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="load[37].Fz" valueReference="117" causality="input" variability="continuous" description="vertical force of load 37 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="load[37].Fy" valueReference="118" causality="input" variability="continuous" description="lateral force of load 37 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="load[38].x" valueReference="119" causality="input" variability="continuous" description="position of load 38 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="load[38].Fz" valueReference="120" causality="input" variability="continuous" description="vertical force of load 38 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="load[38].Fy" valueReference="121" causality="input" variability="continuous" description="lateral force of load 38 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="load[39].x" valueReference="122" causality="input" variability="continuous" description="position of load 39 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="load[39].Fz" valueReference="123" causality="input" variability="continuous" description="vertical force of load 39 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="load[39].Fy" valueReference="124" causality="input" variability="continuous" description="lateral force of load 39 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="load[40].x" valueReference="125" causality="input" variability="continuous" description="position of load 40 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="load[40].Fz" valueReference="126" causality="input" variability="continuous" description="vertical force of load 40 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="load[40].Fy" valueReference="127" causality="input" variability="continuous" description="lateral force of load 40 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="load[41].x" valueReference="128" causality="input" variability="continuous" description="position of load 41 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="load[41].Fz" valueReference="129" causality="input" variability="continuous" description="vertical force of load 41 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="load[41].Fy" valueReference="130" causality="input" variability="continuous" description="lateral force of load 41 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="load[42].x" valueReference="131" causality="input" variability="continuous" description="position of load 42 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="load[42].Fz" valueReference="132" causality="input" variability="continuous" description="vertical force of load 42 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="load[42].Fy" valueReference="133" causality="input" variability="continuous" description="lateral force of load 42 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="load[43].x" valueReference="134" causality="input" variability="continuous" description="position of load 43 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="load[43].Fz" valueReference="135" causality="input" variability="continuous" description="vertical force of load 43 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="load[43].Fy" valueReference="136" causality="input" variability="continuous" description="lateral force of load 43 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="load[44].x" valueReference="137" causality="input" variability="continuous" description="position of load 44 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="load[44].Fz" valueReference="138" causality="input" variability="continuous" description="vertical force of load 44 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="load[44].Fy" valueReference="139" causality="input" variability="continuous" description="lateral force of load 44 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="load[45].x" valueReference="140" causality="input" variability="continuous" description="position of load 45 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="load[45].Fz" valueReference="141" causality="input" variability="continuous" description="vertical force of load 45 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="load[45].Fy" valueReference="142" causality="input" variability="continuous" description="lateral force of load 45 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="load[46].x" valueReference="143" causality="input" variability="continuous" description="position of load 46 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="load[46].Fz" valueReference="144" causality="input" variability="continuous" description="vertical force of load 46 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="load[46].Fy" valueReference="145" causality="input" variability="continuous" description="lateral force of load 46 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="load[47].x" valueReference="146" causality="input" variability="continuous" description="position of load 47 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 148 --><ScalarVariable name="load[47].Fz" valueReference="147" causality="input" variability="continuous" description="vertical force of load 47 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 149 --><ScalarVariable name="load[47].Fy" valueReference="148" causality="input" variability="continuous" description="lateral force of load 47 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 150 --><ScalarVariable name="load[48].x" valueReference="149" causality="input" variability="continuous" description="position of load 48 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 151 --><ScalarVariable name="load[48].Fz" valueReference="150" causality="input" variability="continuous" description="vertical force of load 48 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 152 --><ScalarVariable name="load[48].Fy" valueReference="151" causality="input" variability="continuous" description="lateral force of load 48 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 153 --><ScalarVariable name="load[49].x" valueReference="152" causality="input" variability="continuous" description="position of load 49 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 154 --><ScalarVariable name="load[49].Fz" valueReference="153" causality="input" variability="continuous" description="vertical force of load 49 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 155 --><ScalarVariable name="load[49].Fy" valueReference="154" causality="input" variability="continuous" description="lateral force of load 49 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 156 --><ScalarVariable name="load[50].x" valueReference="155" causality="input" variability="continuous" description="position of load 50 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 157 --><ScalarVariable name="load[50].Fz" valueReference="156" causality="input" variability="continuous" description="vertical force of load 50 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 158 --><ScalarVariable name="load[50].Fy" valueReference="157" causality="input" variability="continuous" description="lateral force of load 50 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 159 --><ScalarVariable name="load[51].x" valueReference="158" causality="input" variability="continuous" description="position of load 51 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 160 --><ScalarVariable name="load[51].Fz" valueReference="159" causality="input" variability="continuous" description="vertical force of load 51 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 161 --><ScalarVariable name="load[51].Fy" valueReference="160" causality="input" variability="continuous" description="lateral force of load 51 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 162 --><ScalarVariable name="load[52].x" valueReference="161" causality="input" variability="continuous" description="position of load 52 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 163 --><ScalarVariable name="load[52].Fz" valueReference="162" causality="input" variability="continuous" description="vertical force of load 52 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 164 --><ScalarVariable name="load[52].Fy" valueReference="163" causality="input" variability="continuous" description="lateral force of load 52 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 165 --><ScalarVariable name="load[53].x" valueReference="164" causality="input" variability="continuous" description="position of load 53 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 166 --><ScalarVariable name="load[53].Fz" valueReference="165" causality="input" variability="continuous" description="vertical force of load 53 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 167 --><ScalarVariable name="load[53].Fy" valueReference="166" causality="input" variability="continuous" description="lateral force of load 53 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 168 --><ScalarVariable name="load[54].x" valueReference="167" causality="input" variability="continuous" description="position of load 54 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 169 --><ScalarVariable name="load[54].Fz" valueReference="168" causality="input" variability="continuous" description="vertical force of load 54 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 170 --><ScalarVariable name="load[54].Fy" valueReference="169" causality="input" variability="continuous" description="lateral force of load 54 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 171 --><ScalarVariable name="load[55].x" valueReference="170" causality="input" variability="continuous" description="position of load 55 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 172 --><ScalarVariable name="load[55].Fz" valueReference="171" causality="input" variability="continuous" description="vertical force of load 55 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 173 --><ScalarVariable name="load[55].Fy" valueReference="172" causality="input" variability="continuous" description="lateral force of load 55 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 174 --><ScalarVariable name="load[56].x" valueReference="173" causality="input" variability="continuous" description="position of load 56 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 175 --><ScalarVariable name="load[56].Fz" valueReference="174" causality="input" variability="continuous" description="vertical force of load 56 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 176 --><ScalarVariable name="load[56].Fy" valueReference="175" causality="input" variability="continuous" description="lateral force of load 56 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 177 --><ScalarVariable name="load[57].x" valueReference="176" causality="input" variability="continuous" description="position of load 57 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 178 --><ScalarVariable name="load[57].Fz" valueReference="177" causality="input" variability="continuous" description="vertical force of load 57 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 179 --><ScalarVariable name="load[57].Fy" valueReference="178" causality="input" variability="continuous" description="lateral force of load 57 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 180 --><ScalarVariable name="load[58].x" valueReference="179" causality="input" variability="continuous" description="position of load 58 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 181 --><ScalarVariable name="load[58].Fz" valueReference="180" causality="input" variability="continuous" description="vertical force of load 58 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 182 --><ScalarVariable name="load[58].Fy" valueReference="181" causality="input" variability="continuous" description="lateral force of load 58 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 183 --><ScalarVariable name="load[59].x" valueReference="182" causality="input" variability="continuous" description="position of load 59 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 184 --><ScalarVariable name="load[59].Fz" valueReference="183" causality="input" variability="continuous" description="vertical force of load 59 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 185 --><ScalarVariable name="load[59].Fy" valueReference="184" causality="input" variability="continuous" description="lateral force of load 59 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 186 --><ScalarVariable name="load[60].x" valueReference="185" causality="input" variability="continuous" description="position of load 60 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 187 --><ScalarVariable name="load[60].Fz" valueReference="186" causality="input" variability="continuous" description="vertical force of load 60 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 188 --><ScalarVariable name="load[60].Fy" valueReference="187" causality="input" variability="continuous" description="lateral force of load 60 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 189 --><ScalarVariable name="load[61].x" valueReference="188" causality="input" variability="continuous" description="position of load 61 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 190 --><ScalarVariable name="load[61].Fz" valueReference="189" causality="input" variability="continuous" description="vertical force of load 61 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 191 --><ScalarVariable name="load[61].Fy" valueReference="190" causality="input" variability="continuous" description="lateral force of load 61 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 192 --><ScalarVariable name="load[62].x" valueReference="191" causality="input" variability="continuous" description="position of load 62 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 193 --><ScalarVariable name="load[62].Fz" valueReference="192" causality="input" variability="continuous" description="vertical force of load 62 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 194 --><ScalarVariable name="load[62].Fy" valueReference="193" causality="input" variability="continuous" description="lateral force of load 62 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 195 --><ScalarVariable name="load[63].x" valueReference="194" causality="input" variability="continuous" description="position of load 63 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 196 --><ScalarVariable name="load[63].Fz" valueReference="195" causality="input" variability="continuous" description="vertical force of load 63 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 197 --><ScalarVariable name="load[63].Fy" valueReference="196" causality="input" variability="continuous" description="lateral force of load 63 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 198 --><ScalarVariable name="load[64].x" valueReference="197" causality="input" variability="continuous" description="position of load 64 from the left support (off the span, x &lt; 0 or x &gt; L, it does nothing)">
      <Real declaredType="Length" start="-1.0"/>
    </ScalarVariable>
    <!-- 199 --><ScalarVariable name="load[64].Fz" valueReference="198" causality="input" variability="continuous" description="vertical force of load 64 on the deck, down positive">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 200 --><ScalarVariable name="load[64].Fy" valueReference="199" causality="input" variability="continuous" description="lateral force of load 64 on the deck (+y)">
      <Real declaredType="Force" start="0.0"/>
    </ScalarVariable>
    <!-- 201 --><ScalarVariable name="load[1].z" valueReference="200" causality="output" variability="continuous" description="vertical rail position under load 1, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 202 --><ScalarVariable name="load[1].vz" valueReference="201" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 1 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 203 --><ScalarVariable name="load[1].y" valueReference="202" causality="output" variability="continuous" description="lateral rail position under load 1">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 204 --><ScalarVariable name="load[1].vy" valueReference="203" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 1 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 205 --><ScalarVariable name="load[2].z" valueReference="204" causality="output" variability="continuous" description="vertical rail position under load 2, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 206 --><ScalarVariable name="load[2].vz" valueReference="205" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 2 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 207 --><ScalarVariable name="load[2].y" valueReference="206" causality="output" variability="continuous" description="lateral rail position under load 2">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 208 --><ScalarVariable name="load[2].vy" valueReference="207" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 2 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 209 --><ScalarVariable name="load[3].z" valueReference="208" causality="output" variability="continuous" description="vertical rail position under load 3, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 210 --><ScalarVariable name="load[3].vz" valueReference="209" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 3 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 211 --><ScalarVariable name="load[3].y" valueReference="210" causality="output" variability="continuous" description="lateral rail position under load 3">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 212 --><ScalarVariable name="load[3].vy" valueReference="211" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 3 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 213 --><ScalarVariable name="load[4].z" valueReference="212" causality="output" variability="continuous" description="vertical rail position under load 4, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 214 --><ScalarVariable name="load[4].vz" valueReference="213" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 4 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 215 --><ScalarVariable name="load[4].y" valueReference="214" causality="output" variability="continuous" description="lateral rail position under load 4">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 216 --><ScalarVariable name="load[4].vy" valueReference="215" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 4 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 217 --><ScalarVariable name="load[5].z" valueReference="216" causality="output" variability="continuous" description="vertical rail position under load 5, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 218 --><ScalarVariable name="load[5].vz" valueReference="217" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 5 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 219 --><ScalarVariable name="load[5].y" valueReference="218" causality="output" variability="continuous" description="lateral rail position under load 5">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 220 --><ScalarVariable name="load[5].vy" valueReference="219" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 5 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 221 --><ScalarVariable name="load[6].z" valueReference="220" causality="output" variability="continuous" description="vertical rail position under load 6, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 222 --><ScalarVariable name="load[6].vz" valueReference="221" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 6 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 223 --><ScalarVariable name="load[6].y" valueReference="222" causality="output" variability="continuous" description="lateral rail position under load 6">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 224 --><ScalarVariable name="load[6].vy" valueReference="223" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 6 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 225 --><ScalarVariable name="load[7].z" valueReference="224" causality="output" variability="continuous" description="vertical rail position under load 7, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 226 --><ScalarVariable name="load[7].vz" valueReference="225" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 7 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 227 --><ScalarVariable name="load[7].y" valueReference="226" causality="output" variability="continuous" description="lateral rail position under load 7">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 228 --><ScalarVariable name="load[7].vy" valueReference="227" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 7 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 229 --><ScalarVariable name="load[8].z" valueReference="228" causality="output" variability="continuous" description="vertical rail position under load 8, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 230 --><ScalarVariable name="load[8].vz" valueReference="229" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 8 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 231 --><ScalarVariable name="load[8].y" valueReference="230" causality="output" variability="continuous" description="lateral rail position under load 8">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 232 --><ScalarVariable name="load[8].vy" valueReference="231" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 8 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 233 --><ScalarVariable name="load[9].z" valueReference="232" causality="output" variability="continuous" description="vertical rail position under load 9, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 234 --><ScalarVariable name="load[9].vz" valueReference="233" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 9 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 235 --><ScalarVariable name="load[9].y" valueReference="234" causality="output" variability="continuous" description="lateral rail position under load 9">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 236 --><ScalarVariable name="load[9].vy" valueReference="235" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 9 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 237 --><ScalarVariable name="load[10].z" valueReference="236" causality="output" variability="continuous" description="vertical rail position under load 10, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 238 --><ScalarVariable name="load[10].vz" valueReference="237" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 10 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 239 --><ScalarVariable name="load[10].y" valueReference="238" causality="output" variability="continuous" description="lateral rail position under load 10">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 240 --><ScalarVariable name="load[10].vy" valueReference="239" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 10 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 241 --><ScalarVariable name="load[11].z" valueReference="240" causality="output" variability="continuous" description="vertical rail position under load 11, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 242 --><ScalarVariable name="load[11].vz" valueReference="241" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 11 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 243 --><ScalarVariable name="load[11].y" valueReference="242" causality="output" variability="continuous" description="lateral rail position under load 11">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 244 --><ScalarVariable name="load[11].vy" valueReference="243" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 11 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 245 --><ScalarVariable name="load[12].z" valueReference="244" causality="output" variability="continuous" description="vertical rail position under load 12, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 246 --><ScalarVariable name="load[12].vz" valueReference="245" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 12 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 247 --><ScalarVariable name="load[12].y" valueReference="246" causality="output" variability="continuous" description="lateral rail position under load 12">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 248 --><ScalarVariable name="load[12].vy" valueReference="247" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 12 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 249 --><ScalarVariable name="load[13].z" valueReference="248" causality="output" variability="continuous" description="vertical rail position under load 13, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 250 --><ScalarVariable name="load[13].vz" valueReference="249" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 13 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 251 --><ScalarVariable name="load[13].y" valueReference="250" causality="output" variability="continuous" description="lateral rail position under load 13">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 252 --><ScalarVariable name="load[13].vy" valueReference="251" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 13 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 253 --><ScalarVariable name="load[14].z" valueReference="252" causality="output" variability="continuous" description="vertical rail position under load 14, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 254 --><ScalarVariable name="load[14].vz" valueReference="253" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 14 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 255 --><ScalarVariable name="load[14].y" valueReference="254" causality="output" variability="continuous" description="lateral rail position under load 14">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 256 --><ScalarVariable name="load[14].vy" valueReference="255" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 14 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 257 --><ScalarVariable name="load[15].z" valueReference="256" causality="output" variability="continuous" description="vertical rail position under load 15, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 258 --><ScalarVariable name="load[15].vz" valueReference="257" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 15 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 259 --><ScalarVariable name="load[15].y" valueReference="258" causality="output" variability="continuous" description="lateral rail position under load 15">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 260 --><ScalarVariable name="load[15].vy" valueReference="259" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 15 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 261 --><ScalarVariable name="load[16].z" valueReference="260" causality="output" variability="continuous" description="vertical rail position under load 16, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 262 --><ScalarVariable name="load[16].vz" valueReference="261" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 16 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 263 --><ScalarVariable name="load[16].y" valueReference="262" causality="output" variability="continuous" description="lateral rail position under load 16">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 264 --><ScalarVariable name="load[16].vy" valueReference="263" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 16 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 265 --><ScalarVariable name="load[17].z" valueReference="264" causality="output" variability="continuous" description="vertical rail position under load 17, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 266 --><ScalarVariable name="load[17].vz" valueReference="265" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 17 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 267 --><ScalarVariable name="load[17].y" valueReference="266" causality="output" variability="continuous" description="lateral rail position under load 17">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 268 --><ScalarVariable name="load[17].vy" valueReference="267" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 17 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 269 --><ScalarVariable name="load[18].z" valueReference="268" causality="output" variability="continuous" description="vertical rail position under load 18, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 270 --><ScalarVariable name="load[18].vz" valueReference="269" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 18 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 271 --><ScalarVariable name="load[18].y" valueReference="270" causality="output" variability="continuous" description="lateral rail position under load 18">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 272 --><ScalarVariable name="load[18].vy" valueReference="271" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 18 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 273 --><ScalarVariable name="load[19].z" valueReference="272" causality="output" variability="continuous" description="vertical rail position under load 19, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 274 --><ScalarVariable name="load[19].vz" valueReference="273" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 19 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 275 --><ScalarVariable name="load[19].y" valueReference="274" causality="output" variability="continuous" description="lateral rail position under load 19">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 276 --><ScalarVariable name="load[19].vy" valueReference="275" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 19 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 277 --><ScalarVariable name="load[20].z" valueReference="276" causality="output" variability="continuous" description="vertical rail position under load 20, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 278 --><ScalarVariable name="load[20].vz" valueReference="277" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 20 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 279 --><ScalarVariable name="load[20].y" valueReference="278" causality="output" variability="continuous" description="lateral rail position under load 20">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 280 --><ScalarVariable name="load[20].vy" valueReference="279" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 20 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 281 --><ScalarVariable name="load[21].z" valueReference="280" causality="output" variability="continuous" description="vertical rail position under load 21, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 282 --><ScalarVariable name="load[21].vz" valueReference="281" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 21 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 283 --><ScalarVariable name="load[21].y" valueReference="282" causality="output" variability="continuous" description="lateral rail position under load 21">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 284 --><ScalarVariable name="load[21].vy" valueReference="283" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 21 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 285 --><ScalarVariable name="load[22].z" valueReference="284" causality="output" variability="continuous" description="vertical rail position under load 22, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 286 --><ScalarVariable name="load[22].vz" valueReference="285" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 22 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 287 --><ScalarVariable name="load[22].y" valueReference="286" causality="output" variability="continuous" description="lateral rail position under load 22">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 288 --><ScalarVariable name="load[22].vy" valueReference="287" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 22 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 289 --><ScalarVariable name="load[23].z" valueReference="288" causality="output" variability="continuous" description="vertical rail position under load 23, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 290 --><ScalarVariable name="load[23].vz" valueReference="289" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 23 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 291 --><ScalarVariable name="load[23].y" valueReference="290" causality="output" variability="continuous" description="lateral rail position under load 23">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 292 --><ScalarVariable name="load[23].vy" valueReference="291" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 23 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 293 --><ScalarVariable name="load[24].z" valueReference="292" causality="output" variability="continuous" description="vertical rail position under load 24, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 294 --><ScalarVariable name="load[24].vz" valueReference="293" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 24 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 295 --><ScalarVariable name="load[24].y" valueReference="294" causality="output" variability="continuous" description="lateral rail position under load 24">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 296 --><ScalarVariable name="load[24].vy" valueReference="295" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 24 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 297 --><ScalarVariable name="load[25].z" valueReference="296" causality="output" variability="continuous" description="vertical rail position under load 25, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 298 --><ScalarVariable name="load[25].vz" valueReference="297" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 25 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 299 --><ScalarVariable name="load[25].y" valueReference="298" causality="output" variability="continuous" description="lateral rail position under load 25">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 300 --><ScalarVariable name="load[25].vy" valueReference="299" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 25 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 301 --><ScalarVariable name="load[26].z" valueReference="300" causality="output" variability="continuous" description="vertical rail position under load 26, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 302 --><ScalarVariable name="load[26].vz" valueReference="301" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 26 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 303 --><ScalarVariable name="load[26].y" valueReference="302" causality="output" variability="continuous" description="lateral rail position under load 26">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 304 --><ScalarVariable name="load[26].vy" valueReference="303" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 26 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 305 --><ScalarVariable name="load[27].z" valueReference="304" causality="output" variability="continuous" description="vertical rail position under load 27, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 306 --><ScalarVariable name="load[27].vz" valueReference="305" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 27 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 307 --><ScalarVariable name="load[27].y" valueReference="306" causality="output" variability="continuous" description="lateral rail position under load 27">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 308 --><ScalarVariable name="load[27].vy" valueReference="307" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 27 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 309 --><ScalarVariable name="load[28].z" valueReference="308" causality="output" variability="continuous" description="vertical rail position under load 28, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 310 --><ScalarVariable name="load[28].vz" valueReference="309" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 28 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 311 --><ScalarVariable name="load[28].y" valueReference="310" causality="output" variability="continuous" description="lateral rail position under load 28">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 312 --><ScalarVariable name="load[28].vy" valueReference="311" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 28 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 313 --><ScalarVariable name="load[29].z" valueReference="312" causality="output" variability="continuous" description="vertical rail position under load 29, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 314 --><ScalarVariable name="load[29].vz" valueReference="313" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 29 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 315 --><ScalarVariable name="load[29].y" valueReference="314" causality="output" variability="continuous" description="lateral rail position under load 29">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 316 --><ScalarVariable name="load[29].vy" valueReference="315" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 29 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 317 --><ScalarVariable name="load[30].z" valueReference="316" causality="output" variability="continuous" description="vertical rail position under load 30, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 318 --><ScalarVariable name="load[30].vz" valueReference="317" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 30 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 319 --><ScalarVariable name="load[30].y" valueReference="318" causality="output" variability="continuous" description="lateral rail position under load 30">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 320 --><ScalarVariable name="load[30].vy" valueReference="319" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 30 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 321 --><ScalarVariable name="load[31].z" valueReference="320" causality="output" variability="continuous" description="vertical rail position under load 31, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 322 --><ScalarVariable name="load[31].vz" valueReference="321" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 31 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 323 --><ScalarVariable name="load[31].y" valueReference="322" causality="output" variability="continuous" description="lateral rail position under load 31">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 324 --><ScalarVariable name="load[31].vy" valueReference="323" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 31 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 325 --><ScalarVariable name="load[32].z" valueReference="324" causality="output" variability="continuous" description="vertical rail position under load 32, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 326 --><ScalarVariable name="load[32].vz" valueReference="325" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 32 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 327 --><ScalarVariable name="load[32].y" valueReference="326" causality="output" variability="continuous" description="lateral rail position under load 32">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 328 --><ScalarVariable name="load[32].vy" valueReference="327" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 32 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 329 --><ScalarVariable name="load[33].z" valueReference="328" causality="output" variability="continuous" description="vertical rail position under load 33, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 330 --><ScalarVariable name="load[33].vz" valueReference="329" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 33 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 331 --><ScalarVariable name="load[33].y" valueReference="330" causality="output" variability="continuous" description="lateral rail position under load 33">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 332 --><ScalarVariable name="load[33].vy" valueReference="331" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 33 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 333 --><ScalarVariable name="load[34].z" valueReference="332" causality="output" variability="continuous" description="vertical rail position under load 34, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 334 --><ScalarVariable name="load[34].vz" valueReference="333" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 34 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 335 --><ScalarVariable name="load[34].y" valueReference="334" causality="output" variability="continuous" description="lateral rail position under load 34">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 336 --><ScalarVariable name="load[34].vy" valueReference="335" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 34 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 337 --><ScalarVariable name="load[35].z" valueReference="336" causality="output" variability="continuous" description="vertical rail position under load 35, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 338 --><ScalarVariable name="load[35].vz" valueReference="337" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 35 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 339 --><ScalarVariable name="load[35].y" valueReference="338" causality="output" variability="continuous" description="lateral rail position under load 35">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 340 --><ScalarVariable name="load[35].vy" valueReference="339" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 35 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 341 --><ScalarVariable name="load[36].z" valueReference="340" causality="output" variability="continuous" description="vertical rail position under load 36, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 342 --><ScalarVariable name="load[36].vz" valueReference="341" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 36 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 343 --><ScalarVariable name="load[36].y" valueReference="342" causality="output" variability="continuous" description="lateral rail position under load 36">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 344 --><ScalarVariable name="load[36].vy" valueReference="343" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 36 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 345 --><ScalarVariable name="load[37].z" valueReference="344" causality="output" variability="continuous" description="vertical rail position under load 37, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 346 --><ScalarVariable name="load[37].vz" valueReference="345" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 37 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 347 --><ScalarVariable name="load[37].y" valueReference="346" causality="output" variability="continuous" description="lateral rail position under load 37">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 348 --><ScalarVariable name="load[37].vy" valueReference="347" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 37 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 349 --><ScalarVariable name="load[38].z" valueReference="348" causality="output" variability="continuous" description="vertical rail position under load 38, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 350 --><ScalarVariable name="load[38].vz" valueReference="349" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 38 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 351 --><ScalarVariable name="load[38].y" valueReference="350" causality="output" variability="continuous" description="lateral rail position under load 38">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 352 --><ScalarVariable name="load[38].vy" valueReference="351" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 38 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 353 --><ScalarVariable name="load[39].z" valueReference="352" causality="output" variability="continuous" description="vertical rail position under load 39, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 354 --><ScalarVariable name="load[39].vz" valueReference="353" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 39 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 355 --><ScalarVariable name="load[39].y" valueReference="354" causality="output" variability="continuous" description="lateral rail position under load 39">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 356 --><ScalarVariable name="load[39].vy" valueReference="355" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 39 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 357 --><ScalarVariable name="load[40].z" valueReference="356" causality="output" variability="continuous" description="vertical rail position under load 40, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 358 --><ScalarVariable name="load[40].vz" valueReference="357" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 40 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 359 --><ScalarVariable name="load[40].y" valueReference="358" causality="output" variability="continuous" description="lateral rail position under load 40">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 360 --><ScalarVariable name="load[40].vy" valueReference="359" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 40 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 361 --><ScalarVariable name="load[41].z" valueReference="360" causality="output" variability="continuous" description="vertical rail position under load 41, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 362 --><ScalarVariable name="load[41].vz" valueReference="361" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 41 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 363 --><ScalarVariable name="load[41].y" valueReference="362" causality="output" variability="continuous" description="lateral rail position under load 41">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 364 --><ScalarVariable name="load[41].vy" valueReference="363" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 41 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 365 --><ScalarVariable name="load[42].z" valueReference="364" causality="output" variability="continuous" description="vertical rail position under load 42, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 366 --><ScalarVariable name="load[42].vz" valueReference="365" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 42 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 367 --><ScalarVariable name="load[42].y" valueReference="366" causality="output" variability="continuous" description="lateral rail position under load 42">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 368 --><ScalarVariable name="load[42].vy" valueReference="367" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 42 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 369 --><ScalarVariable name="load[43].z" valueReference="368" causality="output" variability="continuous" description="vertical rail position under load 43, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 370 --><ScalarVariable name="load[43].vz" valueReference="369" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 43 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 371 --><ScalarVariable name="load[43].y" valueReference="370" causality="output" variability="continuous" description="lateral rail position under load 43">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 372 --><ScalarVariable name="load[43].vy" valueReference="371" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 43 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 373 --><ScalarVariable name="load[44].z" valueReference="372" causality="output" variability="continuous" description="vertical rail position under load 44, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 374 --><ScalarVariable name="load[44].vz" valueReference="373" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 44 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 375 --><ScalarVariable name="load[44].y" valueReference="374" causality="output" variability="continuous" description="lateral rail position under load 44">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 376 --><ScalarVariable name="load[44].vy" valueReference="375" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 44 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 377 --><ScalarVariable name="load[45].z" valueReference="376" causality="output" variability="continuous" description="vertical rail position under load 45, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 378 --><ScalarVariable name="load[45].vz" valueReference="377" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 45 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 379 --><ScalarVariable name="load[45].y" valueReference="378" causality="output" variability="continuous" description="lateral rail position under load 45">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 380 --><ScalarVariable name="load[45].vy" valueReference="379" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 45 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 381 --><ScalarVariable name="load[46].z" valueReference="380" causality="output" variability="continuous" description="vertical rail position under load 46, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 382 --><ScalarVariable name="load[46].vz" valueReference="381" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 46 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 383 --><ScalarVariable name="load[46].y" valueReference="382" causality="output" variability="continuous" description="lateral rail position under load 46">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 384 --><ScalarVariable name="load[46].vy" valueReference="383" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 46 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 385 --><ScalarVariable name="load[47].z" valueReference="384" causality="output" variability="continuous" description="vertical rail position under load 47, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 386 --><ScalarVariable name="load[47].vz" valueReference="385" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 47 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 387 --><ScalarVariable name="load[47].y" valueReference="386" causality="output" variability="continuous" description="lateral rail position under load 47">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 388 --><ScalarVariable name="load[47].vy" valueReference="387" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 47 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 389 --><ScalarVariable name="load[48].z" valueReference="388" causality="output" variability="continuous" description="vertical rail position under load 48, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 390 --><ScalarVariable name="load[48].vz" valueReference="389" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 48 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 391 --><ScalarVariable name="load[48].y" valueReference="390" causality="output" variability="continuous" description="lateral rail position under load 48">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 392 --><ScalarVariable name="load[48].vy" valueReference="391" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 48 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 393 --><ScalarVariable name="load[49].z" valueReference="392" causality="output" variability="continuous" description="vertical rail position under load 49, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 394 --><ScalarVariable name="load[49].vz" valueReference="393" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 49 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 395 --><ScalarVariable name="load[49].y" valueReference="394" causality="output" variability="continuous" description="lateral rail position under load 49">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 396 --><ScalarVariable name="load[49].vy" valueReference="395" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 49 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 397 --><ScalarVariable name="load[50].z" valueReference="396" causality="output" variability="continuous" description="vertical rail position under load 50, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 398 --><ScalarVariable name="load[50].vz" valueReference="397" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 50 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 399 --><ScalarVariable name="load[50].y" valueReference="398" causality="output" variability="continuous" description="lateral rail position under load 50">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 400 --><ScalarVariable name="load[50].vy" valueReference="399" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 50 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 401 --><ScalarVariable name="load[51].z" valueReference="400" causality="output" variability="continuous" description="vertical rail position under load 51, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 402 --><ScalarVariable name="load[51].vz" valueReference="401" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 51 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 403 --><ScalarVariable name="load[51].y" valueReference="402" causality="output" variability="continuous" description="lateral rail position under load 51">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 404 --><ScalarVariable name="load[51].vy" valueReference="403" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 51 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 405 --><ScalarVariable name="load[52].z" valueReference="404" causality="output" variability="continuous" description="vertical rail position under load 52, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 406 --><ScalarVariable name="load[52].vz" valueReference="405" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 52 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 407 --><ScalarVariable name="load[52].y" valueReference="406" causality="output" variability="continuous" description="lateral rail position under load 52">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 408 --><ScalarVariable name="load[52].vy" valueReference="407" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 52 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 409 --><ScalarVariable name="load[53].z" valueReference="408" causality="output" variability="continuous" description="vertical rail position under load 53, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 410 --><ScalarVariable name="load[53].vz" valueReference="409" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 53 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 411 --><ScalarVariable name="load[53].y" valueReference="410" causality="output" variability="continuous" description="lateral rail position under load 53">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 412 --><ScalarVariable name="load[53].vy" valueReference="411" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 53 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 413 --><ScalarVariable name="load[54].z" valueReference="412" causality="output" variability="continuous" description="vertical rail position under load 54, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 414 --><ScalarVariable name="load[54].vz" valueReference="413" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 54 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 415 --><ScalarVariable name="load[54].y" valueReference="414" causality="output" variability="continuous" description="lateral rail position under load 54">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 416 --><ScalarVariable name="load[54].vy" valueReference="415" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 54 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 417 --><ScalarVariable name="load[55].z" valueReference="416" causality="output" variability="continuous" description="vertical rail position under load 55, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 418 --><ScalarVariable name="load[55].vz" valueReference="417" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 55 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 419 --><ScalarVariable name="load[55].y" valueReference="418" causality="output" variability="continuous" description="lateral rail position under load 55">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 420 --><ScalarVariable name="load[55].vy" valueReference="419" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 55 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 421 --><ScalarVariable name="load[56].z" valueReference="420" causality="output" variability="continuous" description="vertical rail position under load 56, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 422 --><ScalarVariable name="load[56].vz" valueReference="421" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 56 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 423 --><ScalarVariable name="load[56].y" valueReference="422" causality="output" variability="continuous" description="lateral rail position under load 56">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 424 --><ScalarVariable name="load[56].vy" valueReference="423" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 56 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 425 --><ScalarVariable name="load[57].z" valueReference="424" causality="output" variability="continuous" description="vertical rail position under load 57, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 426 --><ScalarVariable name="load[57].vz" valueReference="425" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 57 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 427 --><ScalarVariable name="load[57].y" valueReference="426" causality="output" variability="continuous" description="lateral rail position under load 57">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 428 --><ScalarVariable name="load[57].vy" valueReference="427" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 57 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 429 --><ScalarVariable name="load[58].z" valueReference="428" causality="output" variability="continuous" description="vertical rail position under load 58, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 430 --><ScalarVariable name="load[58].vz" valueReference="429" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 58 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 431 --><ScalarVariable name="load[58].y" valueReference="430" causality="output" variability="continuous" description="lateral rail position under load 58">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 432 --><ScalarVariable name="load[58].vy" valueReference="431" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 58 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 433 --><ScalarVariable name="load[59].z" valueReference="432" causality="output" variability="continuous" description="vertical rail position under load 59, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 434 --><ScalarVariable name="load[59].vz" valueReference="433" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 59 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 435 --><ScalarVariable name="load[59].y" valueReference="434" causality="output" variability="continuous" description="lateral rail position under load 59">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 436 --><ScalarVariable name="load[59].vy" valueReference="435" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 59 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 437 --><ScalarVariable name="load[60].z" valueReference="436" causality="output" variability="continuous" description="vertical rail position under load 60, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 438 --><ScalarVariable name="load[60].vz" valueReference="437" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 60 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 439 --><ScalarVariable name="load[60].y" valueReference="438" causality="output" variability="continuous" description="lateral rail position under load 60">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 440 --><ScalarVariable name="load[60].vy" valueReference="439" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 60 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 441 --><ScalarVariable name="load[61].z" valueReference="440" causality="output" variability="continuous" description="vertical rail position under load 61, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 442 --><ScalarVariable name="load[61].vz" valueReference="441" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 61 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 443 --><ScalarVariable name="load[61].y" valueReference="442" causality="output" variability="continuous" description="lateral rail position under load 61">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 444 --><ScalarVariable name="load[61].vy" valueReference="443" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 61 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 445 --><ScalarVariable name="load[62].z" valueReference="444" causality="output" variability="continuous" description="vertical rail position under load 62, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 446 --><ScalarVariable name="load[62].vz" valueReference="445" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 62 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 447 --><ScalarVariable name="load[62].y" valueReference="446" causality="output" variability="continuous" description="lateral rail position under load 62">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 448 --><ScalarVariable name="load[62].vy" valueReference="447" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 62 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 449 --><ScalarVariable name="load[63].z" valueReference="448" causality="output" variability="continuous" description="vertical rail position under load 63, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 450 --><ScalarVariable name="load[63].vz" valueReference="449" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 63 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 451 --><ScalarVariable name="load[63].y" valueReference="450" causality="output" variability="continuous" description="lateral rail position under load 63">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 452 --><ScalarVariable name="load[63].vy" valueReference="451" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 63 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 453 --><ScalarVariable name="load[64].z" valueReference="452" causality="output" variability="continuous" description="vertical rail position under load 64, down positive (the deck deflection)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 454 --><ScalarVariable name="load[64].vz" valueReference="453" causality="output" variability="continuous" description="rate of the vertical rail position under the moving load 64 (w_t + v w_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 455 --><ScalarVariable name="load[64].y" valueReference="454" causality="output" variability="continuous" description="lateral rail position under load 64">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 456 --><ScalarVariable name="load[64].vy" valueReference="455" causality="output" variability="continuous" description="rate of the lateral rail position under the moving load 64 (y_t + v y_x)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 457 --><ScalarVariable name="midspan.z" valueReference="456" causality="output" variability="continuous" description="vertical deflection at midspan, down positive">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 458 --><ScalarVariable name="midspan.az" valueReference="457" causality="output" variability="continuous" description="vertical acceleration at midspan, down positive">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 459 --><ScalarVariable name="midspan.y" valueReference="458" causality="output" variability="continuous" description="lateral deflection at midspan">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 460 --><ScalarVariable name="midspan.ay" valueReference="459" causality="output" variability="continuous" description="lateral acceleration at midspan">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 461 --><ScalarVariable name="load[1].az" valueReference="460" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 1, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 462 --><ScalarVariable name="load[2].az" valueReference="461" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 2, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 463 --><ScalarVariable name="load[3].az" valueReference="462" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 3, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 464 --><ScalarVariable name="load[4].az" valueReference="463" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 4, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 465 --><ScalarVariable name="load[5].az" valueReference="464" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 5, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 466 --><ScalarVariable name="load[6].az" valueReference="465" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 6, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 467 --><ScalarVariable name="load[7].az" valueReference="466" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 7, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 468 --><ScalarVariable name="load[8].az" valueReference="467" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 8, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 469 --><ScalarVariable name="load[9].az" valueReference="468" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 9, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 470 --><ScalarVariable name="load[10].az" valueReference="469" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 10, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 471 --><ScalarVariable name="load[11].az" valueReference="470" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 11, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 472 --><ScalarVariable name="load[12].az" valueReference="471" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 12, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 473 --><ScalarVariable name="load[13].az" valueReference="472" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 13, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 474 --><ScalarVariable name="load[14].az" valueReference="473" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 14, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 475 --><ScalarVariable name="load[15].az" valueReference="474" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 15, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 476 --><ScalarVariable name="load[16].az" valueReference="475" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 16, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 477 --><ScalarVariable name="load[17].az" valueReference="476" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 17, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 478 --><ScalarVariable name="load[18].az" valueReference="477" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 18, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 479 --><ScalarVariable name="load[19].az" valueReference="478" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 19, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 480 --><ScalarVariable name="load[20].az" valueReference="479" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 20, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 481 --><ScalarVariable name="load[21].az" valueReference="480" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 21, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 482 --><ScalarVariable name="load[22].az" valueReference="481" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 22, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 483 --><ScalarVariable name="load[23].az" valueReference="482" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 23, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 484 --><ScalarVariable name="load[24].az" valueReference="483" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 24, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 485 --><ScalarVariable name="load[25].az" valueReference="484" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 25, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 486 --><ScalarVariable name="load[26].az" valueReference="485" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 26, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 487 --><ScalarVariable name="load[27].az" valueReference="486" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 27, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 488 --><ScalarVariable name="load[28].az" valueReference="487" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 28, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 489 --><ScalarVariable name="load[29].az" valueReference="488" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 29, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 490 --><ScalarVariable name="load[30].az" valueReference="489" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 30, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 491 --><ScalarVariable name="load[31].az" valueReference="490" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 31, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 492 --><ScalarVariable name="load[32].az" valueReference="491" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 32, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 493 --><ScalarVariable name="load[33].az" valueReference="492" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 33, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 494 --><ScalarVariable name="load[34].az" valueReference="493" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 34, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 495 --><ScalarVariable name="load[35].az" valueReference="494" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 35, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 496 --><ScalarVariable name="load[36].az" valueReference="495" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 36, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 497 --><ScalarVariable name="load[37].az" valueReference="496" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 37, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 498 --><ScalarVariable name="load[38].az" valueReference="497" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 38, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 499 --><ScalarVariable name="load[39].az" valueReference="498" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 39, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 500 --><ScalarVariable name="load[40].az" valueReference="499" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 40, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 501 --><ScalarVariable name="load[41].az" valueReference="500" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 41, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 502 --><ScalarVariable name="load[42].az" valueReference="501" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 42, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 503 --><ScalarVariable name="load[43].az" valueReference="502" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 43, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 504 --><ScalarVariable name="load[44].az" valueReference="503" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 44, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 505 --><ScalarVariable name="load[45].az" valueReference="504" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 45, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 506 --><ScalarVariable name="load[46].az" valueReference="505" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 46, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 507 --><ScalarVariable name="load[47].az" valueReference="506" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 47, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 508 --><ScalarVariable name="load[48].az" valueReference="507" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 48, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 509 --><ScalarVariable name="load[49].az" valueReference="508" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 49, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 510 --><ScalarVariable name="load[50].az" valueReference="509" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 50, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 511 --><ScalarVariable name="load[51].az" valueReference="510" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 51, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 512 --><ScalarVariable name="load[52].az" valueReference="511" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 52, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 513 --><ScalarVariable name="load[53].az" valueReference="512" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 53, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 514 --><ScalarVariable name="load[54].az" valueReference="513" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 54, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 515 --><ScalarVariable name="load[55].az" valueReference="514" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 55, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 516 --><ScalarVariable name="load[56].az" valueReference="515" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 56, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 517 --><ScalarVariable name="load[57].az" valueReference="516" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 57, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 518 --><ScalarVariable name="load[58].az" valueReference="517" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 58, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 519 --><ScalarVariable name="load[59].az" valueReference="518" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 59, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 520 --><ScalarVariable name="load[60].az" valueReference="519" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 60, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 521 --><ScalarVariable name="load[61].az" valueReference="520" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 61, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 522 --><ScalarVariable name="load[62].az" valueReference="521" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 62, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 523 --><ScalarVariable name="load[63].az" valueReference="522" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 63, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 524 --><ScalarVariable name="load[64].az" valueReference="523" causality="output" variability="continuous" description="vertical rail acceleration under the moving load 64, down positive: w_tt + 2 v w_xt + v^2 w_xx (the convective terms: the load moves through the deflected, moving deck)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies="2 5 7 9 11 12 14 15 17 18 20 21 23 24 26 27 29 30 32 33 35 36 38 39 41 42 44 45 47 48 50 51 53 54 56 57 59 60 62 63 65 66 68 69 71 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93 95 96 98 99 101 102 104 105 107 108 110 111 113 114 116 117 119 120 122 123 125 126 128 129 131 132 134 135 137 138 140 141 143 144 146 147 149 150 152 153 155 156 158 159 161 162 164 165 167 168 170 171 173 174 176 177 179 180 182 183 185 186 188 189 191 192 194 195 197 198 200"/>
      <Unknown index="461" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="462" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="463" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="464" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="465" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="466" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="467" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="468" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="469" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="470" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="471" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="472" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="473" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="474" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="475" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="476" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="477" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="478" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="479" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="480" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="481" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="482" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="483" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="484" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="485" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="486" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="487" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="488" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="489" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="490" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="491" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="492" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="493" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="494" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="495" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="496" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="497" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="498" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="499" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="500" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="501" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="502" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="503" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="504" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="505" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="506" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="507" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="508" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="509" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="510" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="511" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="512" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="513" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="514" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="515" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="516" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="517" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="518" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="519" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="520" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="521" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="522" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="523" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
      <Unknown index="524" dependencies="2 5 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99 100 102 103 105 106 108 109 111 112 114 115 117 118 120 121 123 124 126 127 129 130 132 133 135 136 138 139 141 142 144 145 147 148 150 151 153 154 156 157 159 160 162 163 165 166 168 169 171 172 174 175 177 178 180 181 183 184 186 187 189 190 192 193 195 196 198 199"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
