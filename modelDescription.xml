<?xml version="1.0" encoding="UTF-8"?>
<!-- The interface of the RailVehicle FMU: the single source of truth for variable names and value references
     (fmu_src/tools/gen_vr.py turns it into the C table at build time). Start values are the paper's Table 1
     with the resolutions of docs/model.md; lengths a, c, e, f, b are HALF spacings. -->
<fmiModelDescription fmiVersion="2.0" modelName="RailVehicle" guid="{e42ecb8d-d48c-4c3e-903f-92d9a7949267}"
  description="23-DOF high-speed rail vehicle (Klasztorny 2004): bogie hunting with de Pater microspin friction and lateral flange impacts, Newmark average-acceleration integration"
  author="railfmu developers" version="0.1.0" license="MIT" generationTool="railfmu" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RailVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="fmu_core.c"/>
      <File name="fmi2_cs.c"/>
      <File name="model.c"/>
      <File name="rv_physics.c"/>
      <File name="newmark.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="1"><BaseUnit /></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time"><Real quantity="time" unit="s"/></SimpleType>
    <SimpleType name="Mass"><Real quantity="mass" unit="kg"/></SimpleType>
    <SimpleType name="MomentOfInertia"><Real quantity="momentOfInertia" unit="kg.m2"/></SimpleType>
    <SimpleType name="TranslationalSpringConstant"><Real quantity="translationalSpringConstant" unit="N/m"/></SimpleType>
    <SimpleType name="TranslationalDampingConstant"><Real quantity="translationalDampingConstant" unit="N.s/m"/></SimpleType>
    <SimpleType name="RotationalSpringConstant"><Real quantity="rotationalSpringConstant" unit="N.m/rad"/></SimpleType>
    <SimpleType name="RotationalDampingConstant"><Real quantity="rotationalDampingConstant" unit="N.m.s/rad"/></SimpleType>
    <SimpleType name="Length"><Real quantity="length" unit="m"/></SimpleType>
    <SimpleType name="Angle"><Real quantity="angle" unit="rad"/></SimpleType>
    <SimpleType name="Velocity"><Real quantity="velocity" unit="m/s"/></SimpleType>
    <SimpleType name="AngularVelocity"><Real quantity="angularVelocity" unit="rad/s"/></SimpleType>
    <SimpleType name="Acceleration"><Real quantity="acceleration" unit="m/s2"/></SimpleType>
    <SimpleType name="AngularAcceleration"><Real quantity="angularAcceleration" unit="rad/s2"/></SimpleType>
    <SimpleType name="Force"><Real quantity="force" unit="N"/></SimpleType>
    <SimpleType name="ShearModulus"><Real quantity="shearModulus" unit="Pa"/></SimpleType>
    <SimpleType name="Factor"><Real quantity="factor" unit="1"/></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: invalid arguments, calling sequence, non-convergence"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logEvents" description="events such as the onset and end of flange contact"/>
    <Category name="logAll" description="everything, including calls"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="M_w" valueReference="1" causality="parameter" variability="fixed" description="mass of a wheelset">
      <Real declaredType="Mass" start="2400.0" min="0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="J_wz" valueReference="2" causality="parameter" variability="fixed" description="yaw moment of inertia of a wheelset">
      <Real declaredType="MomentOfInertia" start="1350.0" min="0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="M_f" valueReference="3" causality="parameter" variability="fixed" description="mass of a truck frame with its motors">
      <Real declaredType="Mass" start="4950.0" min="0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="J_fx" valueReference="4" causality="parameter" variability="fixed" description="roll moment of inertia of a truck frame">
      <Real declaredType="MomentOfInertia" start="1950.0" min="0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="J_fy" valueReference="5" causality="parameter" variability="fixed" description="pitch moment of inertia of a truck frame">
      <Real declaredType="MomentOfInertia" start="6150.0" min="0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="J_fz" valueReference="6" causality="parameter" variability="fixed" description="yaw moment of inertia of a truck frame">
      <Real declaredType="MomentOfInertia" start="7900.0" min="0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="M_b" valueReference="7" causality="parameter" variability="fixed" description="mass of the car body">
      <Real declaredType="Mass" start="36000.0" min="0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="J_bx" valueReference="8" causality="parameter" variability="fixed" description="roll moment of inertia of the car body">
      <Real declaredType="MomentOfInertia" start="85700.0" min="0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="J_by" valueReference="9" causality="parameter" variability="fixed" description="pitch moment of inertia of the car body">
      <Real declaredType="MomentOfInertia" start="1894000.0" min="0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="J_bz" valueReference="10" causality="parameter" variability="fixed" description="yaw moment of inertia of the car body">
      <Real declaredType="MomentOfInertia" start="1800000.0" min="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="k_1v" valueReference="11" causality="parameter" variability="fixed" description="primary vertical stiffness, per element (8 elements)">
      <Real declaredType="TranslationalSpringConstant" start="1270000.0" min="0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="c_1v" valueReference="12" causality="parameter" variability="fixed" description="primary vertical damping, per element">
      <Real declaredType="TranslationalDampingConstant" start="9815.0" min="0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="k_1h" valueReference="13" causality="parameter" variability="fixed" description="primary lateral stiffness, per element (8 elements)">
      <Real declaredType="TranslationalSpringConstant" start="1270000.0" min="0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="c_1h" valueReference="14" causality="parameter" variability="fixed" description="primary lateral damping, per element">
      <Real declaredType="TranslationalDampingConstant" start="9815.0" min="0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="k_1phi" valueReference="15" causality="parameter" variability="fixed" description="primary yaw stiffness, per wheelset">
      <Real declaredType="RotationalSpringConstant" start="1435000.0" min="0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="c_1phi" valueReference="16" causality="parameter" variability="fixed" description="primary yaw damping, per wheelset">
      <Real declaredType="RotationalDampingConstant" start="11000.0" min="0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="k_2v" valueReference="17" causality="parameter" variability="fixed" description="secondary vertical stiffness, per element (4 elements)">
      <Real declaredType="TranslationalSpringConstant" start="443500.0" min="0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="c_2v" valueReference="18" causality="parameter" variability="fixed" description="secondary vertical damping, per element">
      <Real declaredType="TranslationalDampingConstant" start="21675.0" min="0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="k_2h" valueReference="19" causality="parameter" variability="fixed" description="secondary lateral stiffness, per element (4 elements)">
      <Real declaredType="TranslationalSpringConstant" start="443500.0" min="0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="c_2h" valueReference="20" causality="parameter" variability="fixed" description="secondary lateral damping, per element">
      <Real declaredType="TranslationalDampingConstant" start="21675.0" min="0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="k_2phi" valueReference="21" causality="parameter" variability="fixed" description="secondary yaw stiffness, per truck">
      <Real declaredType="RotationalSpringConstant" start="1419000.0" min="0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="c_2phi" valueReference="22" causality="parameter" variability="fixed" description="secondary yaw damping, per truck">
      <Real declaredType="RotationalDampingConstant" start="68800.0" min="0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="r" valueReference="23" causality="parameter" variability="fixed" description="rolling radius of the central tread">
      <Real declaredType="Length" start="0.5" min="0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="a_0" valueReference="24" causality="parameter" variability="fixed" description="flange cantilever length (vertical distance A0-Ac), eq. 7">
      <Real declaredType="Length" start="0.015" min="0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="h_0" valueReference="25" causality="parameter" variability="fixed" description="flange thickness at the contact point A0, eq. 7">
      <Real declaredType="Length" start="0.03" min="0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="eta" valueReference="26" causality="parameter" variability="fixed" description="flange stiffness correction coefficient, eq. 7">
      <Real declaredType="Factor" start="1.0" min="0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="G" valueReference="27" causality="parameter" variability="fixed" description="shear modulus of the flange material, eq. 7">
      <Real declaredType="ShearModulus" start="81000000000.0" min="0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="a" valueReference="28" causality="parameter" variability="fixed" description="half the spacing of the truck centres">
      <Real declaredType="Length" start="8.75" min="0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="c" valueReference="29" causality="parameter" variability="fixed" description="half the wheelbase of a truck">
      <Real declaredType="Length" start="1.25" min="0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="e" valueReference="30" causality="parameter" variability="fixed" description="half the lateral spacing of the primary vertical springs">
      <Real declaredType="Length" start="0.95" min="0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="f" valueReference="31" causality="parameter" variability="fixed" description="half the lateral spacing of the secondary vertical springs">
      <Real declaredType="Length" start="1.05" min="0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="b_v" valueReference="32" causality="parameter" variability="fixed" description="vertical distance of the secondary lateral springs from the body centre O_v">
      <Real declaredType="Length" start="1.1"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="b_f" valueReference="33" causality="parameter" variability="fixed" description="vertical distance of the secondary lateral springs from the truck centre O_f">
      <Real declaredType="Length" start="0.3"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="h_f" valueReference="34" causality="parameter" variability="fixed" description="vertical distance of the primary lateral springs below the truck centre O_f">
      <Real declaredType="Length" start="0.6"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="b" valueReference="35" causality="parameter" variability="fixed" description="half the rail gauge (contact point spacing)">
      <Real declaredType="Length" start="0.75" min="0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="gamma" valueReference="36" causality="parameter" variability="fixed" description="tread conicity (docs/model.md: 1/40)">
      <Real declaredType="Factor" start="0.025" min="0" max="0.5"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="d" valueReference="37" causality="parameter" variability="fixed" description="nominal flange clearance">
      <Real declaredType="Length" start="0.015" min="0"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="mu" valueReference="38" causality="parameter" variability="tunable" description="wheel-rail kinetic friction coefficient">
      <Real declaredType="Factor" start="0.06" min="0" max="1"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="g" valueReference="39" causality="parameter" variability="fixed" description="gravitational acceleration">
      <Real declaredType="Acceleration" start="9.81" min="0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="v" valueReference="40" causality="parameter" variability="tunable" description="service speed v-bar (tunable during the run)">
      <Real declaredType="Velocity" displayUnit="km/h" start="69.44444444444444" min="0" max="200"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="x_0" valueReference="41" causality="parameter" variability="fixed" description="position of the body centre along the track at t = 0">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="h" valueReference="42" causality="parameter" variability="fixed" description="internal Newmark step (upper bound; sub-steps are equal within a communication step; with tolerance &gt; 0 the largest adaptive step)">
      <Real declaredType="Time" start="0.0001" min="0" max="0.01"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="lambda" valueReference="43" causality="parameter" variability="tunable" description="friction smoothing speed of eq. 6">
      <Real declaredType="Velocity" start="0.01" min="0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="epsilon" valueReference="44" causality="parameter" variability="tunable" description="tolerance of the force iteration (max norm)">
      <Real declaredType="Force" start="0.01" min="0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="maxIterations" valueReference="45" causality="parameter" variability="tunable" description="maximum force iterations per internal step">
      <Integer start="100" min="1" max="1000000"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="q_start[1]" valueReference="46" causality="parameter" variability="fixed" description="initial value of q1: lateral displacement u_1 of wheelset 1">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="q_start[2]" valueReference="47" causality="parameter" variability="fixed" description="initial value of q2: yaw (snaking) angle phi_1 of wheelset 1">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="q_start[3]" valueReference="48" causality="parameter" variability="fixed" description="initial value of q3: lateral displacement u_2 of wheelset 2">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="q_start[4]" valueReference="49" causality="parameter" variability="fixed" description="initial value of q4: yaw (snaking) angle phi_2 of wheelset 2">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="q_start[5]" valueReference="50" causality="parameter" variability="fixed" description="initial value of q5: lateral displacement u_3 of wheelset 3">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="q_start[6]" valueReference="51" causality="parameter" variability="fixed" description="initial value of q6: yaw (snaking) angle phi_3 of wheelset 3">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="q_start[7]" valueReference="52" causality="parameter" variability="fixed" description="initial value of q7: lateral displacement u_4 of wheelset 4">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="q_start[8]" valueReference="53" causality="parameter" variability="fixed" description="initial value of q8: yaw (snaking) angle phi_4 of wheelset 4">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="q_start[9]" valueReference="54" causality="parameter" variability="fixed" description="initial value of q9: lateral displacement of truck 1">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="q_start[10]" valueReference="55" causality="parameter" variability="fixed" description="initial value of q10: vertical displacement (down) of truck 1">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="q_start[11]" valueReference="56" causality="parameter" variability="fixed" description="initial value of q11: roll angle of truck 1">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="q_start[12]" valueReference="57" causality="parameter" variability="fixed" description="initial value of q12: pitch angle of truck 1">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="q_start[13]" valueReference="58" causality="parameter" variability="fixed" description="initial value of q13: yaw angle of truck 1">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="q_start[14]" valueReference="59" causality="parameter" variability="fixed" description="initial value of q14: lateral displacement of truck 2">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="q_start[15]" valueReference="60" causality="parameter" variability="fixed" description="initial value of q15: vertical displacement (down) of truck 2">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="q_start[16]" valueReference="61" causality="parameter" variability="fixed" description="initial value of q16: roll angle of truck 2">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="q_start[17]" valueReference="62" causality="parameter" variability="fixed" description="initial value of q17: pitch angle of truck 2">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="q_start[18]" valueReference="63" causality="parameter" variability="fixed" description="initial value of q18: yaw angle of truck 2">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="q_start[19]" valueReference="64" causality="parameter" variability="fixed" description="initial value of q19: lateral displacement of the body">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="q_start[20]" valueReference="65" causality="parameter" variability="fixed" description="initial value of q20: vertical displacement (down) of the body">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="q_start[21]" valueReference="66" causality="parameter" variability="fixed" description="initial value of q21: roll angle of the body">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="q_start[22]" valueReference="67" causality="parameter" variability="fixed" description="initial value of q22: pitch angle of the body">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="q_start[23]" valueReference="68" causality="parameter" variability="fixed" description="initial value of q23: yaw angle of the body">
      <Real declaredType="Angle" start="0.0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="qd_start[1]" valueReference="69" causality="parameter" variability="fixed" description="initial rate of q1">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="qd_start[2]" valueReference="70" causality="parameter" variability="fixed" description="initial rate of q2">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="qd_start[3]" valueReference="71" causality="parameter" variability="fixed" description="initial rate of q3">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="qd_start[4]" valueReference="72" causality="parameter" variability="fixed" description="initial rate of q4">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="qd_start[5]" valueReference="73" causality="parameter" variability="fixed" description="initial rate of q5">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="qd_start[6]" valueReference="74" causality="parameter" variability="fixed" description="initial rate of q6">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="qd_start[7]" valueReference="75" causality="parameter" variability="fixed" description="initial rate of q7">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="qd_start[8]" valueReference="76" causality="parameter" variability="fixed" description="initial rate of q8">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="qd_start[9]" valueReference="77" causality="parameter" variability="fixed" description="initial rate of q9">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="qd_start[10]" valueReference="78" causality="parameter" variability="fixed" description="initial rate of q10">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="qd_start[11]" valueReference="79" causality="parameter" variability="fixed" description="initial rate of q11">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="qd_start[12]" valueReference="80" causality="parameter" variability="fixed" description="initial rate of q12">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="qd_start[13]" valueReference="81" causality="parameter" variability="fixed" description="initial rate of q13">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="qd_start[14]" valueReference="82" causality="parameter" variability="fixed" description="initial rate of q14">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="qd_start[15]" valueReference="83" causality="parameter" variability="fixed" description="initial rate of q15">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="qd_start[16]" valueReference="84" causality="parameter" variability="fixed" description="initial rate of q16">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="qd_start[17]" valueReference="85" causality="parameter" variability="fixed" description="initial rate of q17">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="qd_start[18]" valueReference="86" causality="parameter" variability="fixed" description="initial rate of q18">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="qd_start[19]" valueReference="87" causality="parameter" variability="fixed" description="initial rate of q19">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="qd_start[20]" valueReference="88" causality="parameter" variability="fixed" description="initial rate of q20">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="qd_start[21]" valueReference="89" causality="parameter" variability="fixed" description="initial rate of q21">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="qd_start[22]" valueReference="90" causality="parameter" variability="fixed" description="initial rate of q22">
      <Real declaredType="AngularVelocity" start="0.0"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="qd_start[23]" valueReference="91" causality="parameter" variability="fixed" description="initial rate of q23">
      <Real declaredType="AngularVelocity" start="0.01"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="wheelset[1].rail.y" valueReference="92" causality="input" variability="continuous" description="rail lateral position under wheelset 1">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="wheelset[1].rail.z" valueReference="93" causality="input" variability="continuous" description="rail vertical position (down positive) under wheelset 1">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="wheelset[1].rail.vy" valueReference="94" causality="input" variability="continuous" description="rail lateral velocity under wheelset 1">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="wheelset[1].rail.vz" valueReference="95" causality="input" variability="continuous" description="rail vertical velocity (down positive) under wheelset 1">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="wheelset[2].rail.y" valueReference="96" causality="input" variability="continuous" description="rail lateral position under wheelset 2">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="wheelset[2].rail.z" valueReference="97" causality="input" variability="continuous" description="rail vertical position (down positive) under wheelset 2">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="wheelset[2].rail.vy" valueReference="98" causality="input" variability="continuous" description="rail lateral velocity under wheelset 2">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="wheelset[2].rail.vz" valueReference="99" causality="input" variability="continuous" description="rail vertical velocity (down positive) under wheelset 2">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="wheelset[3].rail.y" valueReference="100" causality="input" variability="continuous" description="rail lateral position under wheelset 3">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="wheelset[3].rail.z" valueReference="101" causality="input" variability="continuous" description="rail vertical position (down positive) under wheelset 3">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="wheelset[3].rail.vy" valueReference="102" causality="input" variability="continuous" description="rail lateral velocity under wheelset 3">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="wheelset[3].rail.vz" valueReference="103" causality="input" variability="continuous" description="rail vertical velocity (down positive) under wheelset 3">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="wheelset[4].rail.y" valueReference="104" causality="input" variability="continuous" description="rail lateral position under wheelset 4">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="wheelset[4].rail.z" valueReference="105" causality="input" variability="continuous" description="rail vertical position (down positive) under wheelset 4">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="wheelset[4].rail.vy" valueReference="106" causality="input" variability="continuous" description="rail lateral velocity under wheelset 4">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="wheelset[4].rail.vz" valueReference="107" causality="input" variability="continuous" description="rail vertical velocity (down positive) under wheelset 4">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="q[1]" valueReference="108" causality="output" variability="continuous" description="q1: lateral displacement u_1 of wheelset 1">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="q[2]" valueReference="109" causality="output" variability="continuous" description="q2: yaw (snaking) angle phi_1 of wheelset 1">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="q[3]" valueReference="110" causality="output" variability="continuous" description="q3: lateral displacement u_2 of wheelset 2">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="q[4]" valueReference="111" causality="output" variability="continuous" description="q4: yaw (snaking) angle phi_2 of wheelset 2">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="q[5]" valueReference="112" causality="output" variability="continuous" description="q5: lateral displacement u_3 of wheelset 3">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="q[6]" valueReference="113" causality="output" variability="continuous" description="q6: yaw (snaking) angle phi_3 of wheelset 3">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="q[7]" valueReference="114" causality="output" variability="continuous" description="q7: lateral displacement u_4 of wheelset 4">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="q[8]" valueReference="115" causality="output" variability="continuous" description="q8: yaw (snaking) angle phi_4 of wheelset 4">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="q[9]" valueReference="116" causality="output" variability="continuous" description="q9: lateral displacement of truck 1">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="q[10]" valueReference="117" causality="output" variability="continuous" description="q10: vertical displacement (down) of truck 1">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="q[11]" valueReference="118" causality="output" variability="continuous" description="q11: roll angle of truck 1">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="q[12]" valueReference="119" causality="output" variability="continuous" description="q12: pitch angle of truck 1">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="q[13]" valueReference="120" causality="output" variability="continuous" description="q13: yaw angle of truck 1">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="q[14]" valueReference="121" causality="output" variability="continuous" description="q14: lateral displacement of truck 2">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="q[15]" valueReference="122" causality="output" variability="continuous" description="q15: vertical displacement (down) of truck 2">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="q[16]" valueReference="123" causality="output" variability="continuous" description="q16: roll angle of truck 2">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="q[17]" valueReference="124" causality="output" variability="continuous" description="q17: pitch angle of truck 2">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="q[18]" valueReference="125" causality="output" variability="continuous" description="q18: yaw angle of truck 2">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="q[19]" valueReference="126" causality="output" variability="continuous" description="q19: lateral displacement of the body">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="q[20]" valueReference="127" causality="output" variability="continuous" description="q20: vertical displacement (down) of the body">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="q[21]" valueReference="128" causality="output" variability="continuous" description="q21: roll angle of the body">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="q[22]" valueReference="129" causality="output" variability="continuous" description="q22: pitch angle of the body">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="q[23]" valueReference="130" causality="output" variability="continuous" description="q23: yaw angle of the body">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="qd[1]" valueReference="131" causality="output" variability="continuous" description="rate of q1">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="qd[2]" valueReference="132" causality="output" variability="continuous" description="rate of q2">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="qd[3]" valueReference="133" causality="output" variability="continuous" description="rate of q3">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="qd[4]" valueReference="134" causality="output" variability="continuous" description="rate of q4">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="qd[5]" valueReference="135" causality="output" variability="continuous" description="rate of q5">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="qd[6]" valueReference="136" causality="output" variability="continuous" description="rate of q6">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="qd[7]" valueReference="137" causality="output" variability="continuous" description="rate of q7">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="qd[8]" valueReference="138" causality="output" variability="continuous" description="rate of q8">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="qd[9]" valueReference="139" causality="output" variability="continuous" description="rate of q9">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="qd[10]" valueReference="140" causality="output" variability="continuous" description="rate of q10">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="qd[11]" valueReference="141" causality="output" variability="continuous" description="rate of q11">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="qd[12]" valueReference="142" causality="output" variability="continuous" description="rate of q12">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="qd[13]" valueReference="143" causality="output" variability="continuous" description="rate of q13">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="qd[14]" valueReference="144" causality="output" variability="continuous" description="rate of q14">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="qd[15]" valueReference="145" causality="output" variability="continuous" description="rate of q15">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="qd[16]" valueReference="146" causality="output" variability="continuous" description="rate of q16">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 148 --><ScalarVariable name="qd[17]" valueReference="147" causality="output" variability="continuous" description="rate of q17">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 149 --><ScalarVariable name="qd[18]" valueReference="148" causality="output" variability="continuous" description="rate of q18">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 150 --><ScalarVariable name="qd[19]" valueReference="149" causality="output" variability="continuous" description="rate of q19">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 151 --><ScalarVariable name="qd[20]" valueReference="150" causality="output" variability="continuous" description="rate of q20">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 152 --><ScalarVariable name="qd[21]" valueReference="151" causality="output" variability="continuous" description="rate of q21">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 153 --><ScalarVariable name="qd[22]" valueReference="152" causality="output" variability="continuous" description="rate of q22">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 154 --><ScalarVariable name="qd[23]" valueReference="153" causality="output" variability="continuous" description="rate of q23">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 155 --><ScalarVariable name="qdd[1]" valueReference="154" causality="output" variability="continuous" description="acceleration of q1">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 156 --><ScalarVariable name="qdd[2]" valueReference="155" causality="output" variability="continuous" description="acceleration of q2">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 157 --><ScalarVariable name="qdd[3]" valueReference="156" causality="output" variability="continuous" description="acceleration of q3">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 158 --><ScalarVariable name="qdd[4]" valueReference="157" causality="output" variability="continuous" description="acceleration of q4">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 159 --><ScalarVariable name="qdd[5]" valueReference="158" causality="output" variability="continuous" description="acceleration of q5">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 160 --><ScalarVariable name="qdd[6]" valueReference="159" causality="output" variability="continuous" description="acceleration of q6">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 161 --><ScalarVariable name="qdd[7]" valueReference="160" causality="output" variability="continuous" description="acceleration of q7">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 162 --><ScalarVariable name="qdd[8]" valueReference="161" causality="output" variability="continuous" description="acceleration of q8">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 163 --><ScalarVariable name="qdd[9]" valueReference="162" causality="output" variability="continuous" description="acceleration of q9">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 164 --><ScalarVariable name="qdd[10]" valueReference="163" causality="output" variability="continuous" description="acceleration of q10">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 165 --><ScalarVariable name="qdd[11]" valueReference="164" causality="output" variability="continuous" description="acceleration of q11">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 166 --><ScalarVariable name="qdd[12]" valueReference="165" causality="output" variability="continuous" description="acceleration of q12">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 167 --><ScalarVariable name="qdd[13]" valueReference="166" causality="output" variability="continuous" description="acceleration of q13">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 168 --><ScalarVariable name="qdd[14]" valueReference="167" causality="output" variability="continuous" description="acceleration of q14">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 169 --><ScalarVariable name="qdd[15]" valueReference="168" causality="output" variability="continuous" description="acceleration of q15">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 170 --><ScalarVariable name="qdd[16]" valueReference="169" causality="output" variability="continuous" description="acceleration of q16">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 171 --><ScalarVariable name="qdd[17]" valueReference="170" causality="output" variability="continuous" description="acceleration of q17">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 172 --><ScalarVariable name="qdd[18]" valueReference="171" causality="output" variability="continuous" description="acceleration of q18">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 173 --><ScalarVariable name="qdd[19]" valueReference="172" causality="output" variability="continuous" description="acceleration of q19">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 174 --><ScalarVariable name="qdd[20]" valueReference="173" causality="output" variability="continuous" description="acceleration of q20">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 175 --><ScalarVariable name="qdd[21]" valueReference="174" causality="output" variability="continuous" description="acceleration of q21">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 176 --><ScalarVariable name="qdd[22]" valueReference="175" causality="output" variability="continuous" description="acceleration of q22">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 177 --><ScalarVariable name="qdd[23]" valueReference="176" causality="output" variability="continuous" description="acceleration of q23">
      <Real declaredType="AngularAcceleration"/>
    </ScalarVariable>
    <!-- 178 --><ScalarVariable name="wheelset[1].y" valueReference="177" causality="output" variability="continuous" description="lateral position of the wheelset (q1) (wheelset 1)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 179 --><ScalarVariable name="wheelset[1].yaw" valueReference="178" causality="output" variability="continuous" description="snaking angle of the wheelset (q2) (wheelset 1)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 180 --><ScalarVariable name="wheelset[1].x" valueReference="179" causality="output" variability="continuous" description="position of the wheelset along the track (wheelset 1)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 181 --><ScalarVariable name="wheelset[1].P_1" valueReference="180" causality="output" variability="continuous" description="vertical load of wheel 1 (+y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 182 --><ScalarVariable name="wheelset[1].P_2" valueReference="181" causality="output" variability="continuous" description="vertical load of wheel 2 (-y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 183 --><ScalarVariable name="wheelset[1].P_h1" valueReference="182" causality="output" variability="continuous" description="flange force of wheel 1, eq. 9 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 184 --><ScalarVariable name="wheelset[1].P_h2" valueReference="183" causality="output" variability="continuous" description="flange force of wheel 2, eq. 9 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 185 --><ScalarVariable name="wheelset[1].F_x1" valueReference="184" causality="output" variability="continuous" description="longitudinal friction force of wheel 1, eq. 6 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 186 --><ScalarVariable name="wheelset[1].F_x2" valueReference="185" causality="output" variability="continuous" description="longitudinal friction force of wheel 2, eq. 6 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 187 --><ScalarVariable name="wheelset[1].F_y1" valueReference="186" causality="output" variability="continuous" description="lateral friction force of wheel 1, eq. 6 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 188 --><ScalarVariable name="wheelset[1].F_y2" valueReference="187" causality="output" variability="continuous" description="lateral friction force of wheel 2, eq. 6 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 189 --><ScalarVariable name="wheelset[1].railFy" valueReference="188" causality="output" variability="continuous" description="lateral force of the wheelset on the rails (+y), the reaction to its lateral load of eq. 18 (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 190 --><ScalarVariable name="wheelset[1].railFz" valueReference="189" causality="output" variability="continuous" description="vertical force of the wheelset on the rails, P_1 + P_2 = 2 G_s + primary forces - M_w rail.az (down positive) (wheelset 1)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 191 --><ScalarVariable name="wheelset[2].y" valueReference="190" causality="output" variability="continuous" description="lateral position of the wheelset (q3) (wheelset 2)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 192 --><ScalarVariable name="wheelset[2].yaw" valueReference="191" causality="output" variability="continuous" description="snaking angle of the wheelset (q4) (wheelset 2)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 193 --><ScalarVariable name="wheelset[2].x" valueReference="192" causality="output" variability="continuous" description="position of the wheelset along the track (wheelset 2)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 194 --><ScalarVariable name="wheelset[2].P_1" valueReference="193" causality="output" variability="continuous" description="vertical load of wheel 1 (+y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 195 --><ScalarVariable name="wheelset[2].P_2" valueReference="194" causality="output" variability="continuous" description="vertical load of wheel 2 (-y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 196 --><ScalarVariable name="wheelset[2].P_h1" valueReference="195" causality="output" variability="continuous" description="flange force of wheel 1, eq. 9 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 197 --><ScalarVariable name="wheelset[2].P_h2" valueReference="196" causality="output" variability="continuous" description="flange force of wheel 2, eq. 9 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 198 --><ScalarVariable name="wheelset[2].F_x1" valueReference="197" causality="output" variability="continuous" description="longitudinal friction force of wheel 1, eq. 6 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 199 --><ScalarVariable name="wheelset[2].F_x2" valueReference="198" causality="output" variability="continuous" description="longitudinal friction force of wheel 2, eq. 6 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 200 --><ScalarVariable name="wheelset[2].F_y1" valueReference="199" causality="output" variability="continuous" description="lateral friction force of wheel 1, eq. 6 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 201 --><ScalarVariable name="wheelset[2].F_y2" valueReference="200" causality="output" variability="continuous" description="lateral friction force of wheel 2, eq. 6 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 202 --><ScalarVariable name="wheelset[2].railFy" valueReference="201" causality="output" variability="continuous" description="lateral force of the wheelset on the rails (+y), the reaction to its lateral load of eq. 18 (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 203 --><ScalarVariable name="wheelset[2].railFz" valueReference="202" causality="output" variability="continuous" description="vertical force of the wheelset on the rails, P_1 + P_2 = 2 G_s + primary forces - M_w rail.az (down positive) (wheelset 2)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 204 --><ScalarVariable name="wheelset[3].y" valueReference="203" causality="output" variability="continuous" description="lateral position of the wheelset (q5) (wheelset 3)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 205 --><ScalarVariable name="wheelset[3].yaw" valueReference="204" causality="output" variability="continuous" description="snaking angle of the wheelset (q6) (wheelset 3)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 206 --><ScalarVariable name="wheelset[3].x" valueReference="205" causality="output" variability="continuous" description="position of the wheelset along the track (wheelset 3)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 207 --><ScalarVariable name="wheelset[3].P_1" valueReference="206" causality="output" variability="continuous" description="vertical load of wheel 1 (+y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 208 --><ScalarVariable name="wheelset[3].P_2" valueReference="207" causality="output" variability="continuous" description="vertical load of wheel 2 (-y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 209 --><ScalarVariable name="wheelset[3].P_h1" valueReference="208" causality="output" variability="continuous" description="flange force of wheel 1, eq. 9 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 210 --><ScalarVariable name="wheelset[3].P_h2" valueReference="209" causality="output" variability="continuous" description="flange force of wheel 2, eq. 9 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 211 --><ScalarVariable name="wheelset[3].F_x1" valueReference="210" causality="output" variability="continuous" description="longitudinal friction force of wheel 1, eq. 6 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 212 --><ScalarVariable name="wheelset[3].F_x2" valueReference="211" causality="output" variability="continuous" description="longitudinal friction force of wheel 2, eq. 6 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 213 --><ScalarVariable name="wheelset[3].F_y1" valueReference="212" causality="output" variability="continuous" description="lateral friction force of wheel 1, eq. 6 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 214 --><ScalarVariable name="wheelset[3].F_y2" valueReference="213" causality="output" variability="continuous" description="lateral friction force of wheel 2, eq. 6 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 215 --><ScalarVariable name="wheelset[3].railFy" valueReference="214" causality="output" variability="continuous" description="lateral force of the wheelset on the rails (+y), the reaction to its lateral load of eq. 18 (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 216 --><ScalarVariable name="wheelset[3].railFz" valueReference="215" causality="output" variability="continuous" description="vertical force of the wheelset on the rails, P_1 + P_2 = 2 G_s + primary forces - M_w rail.az (down positive) (wheelset 3)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 217 --><ScalarVariable name="wheelset[4].y" valueReference="216" causality="output" variability="continuous" description="lateral position of the wheelset (q7) (wheelset 4)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 218 --><ScalarVariable name="wheelset[4].yaw" valueReference="217" causality="output" variability="continuous" description="snaking angle of the wheelset (q8) (wheelset 4)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 219 --><ScalarVariable name="wheelset[4].x" valueReference="218" causality="output" variability="continuous" description="position of the wheelset along the track (wheelset 4)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 220 --><ScalarVariable name="wheelset[4].P_1" valueReference="219" causality="output" variability="continuous" description="vertical load of wheel 1 (+y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 221 --><ScalarVariable name="wheelset[4].P_2" valueReference="220" causality="output" variability="continuous" description="vertical load of wheel 2 (-y side), eqs. 15-16, less half the wheelset's inertia M_w rail.az (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 222 --><ScalarVariable name="wheelset[4].P_h1" valueReference="221" causality="output" variability="continuous" description="flange force of wheel 1, eq. 9 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 223 --><ScalarVariable name="wheelset[4].P_h2" valueReference="222" causality="output" variability="continuous" description="flange force of wheel 2, eq. 9 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 224 --><ScalarVariable name="wheelset[4].F_x1" valueReference="223" causality="output" variability="continuous" description="longitudinal friction force of wheel 1, eq. 6 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 225 --><ScalarVariable name="wheelset[4].F_x2" valueReference="224" causality="output" variability="continuous" description="longitudinal friction force of wheel 2, eq. 6 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 226 --><ScalarVariable name="wheelset[4].F_y1" valueReference="225" causality="output" variability="continuous" description="lateral friction force of wheel 1, eq. 6 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 227 --><ScalarVariable name="wheelset[4].F_y2" valueReference="226" causality="output" variability="continuous" description="lateral friction force of wheel 2, eq. 6 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 228 --><ScalarVariable name="wheelset[4].railFy" valueReference="227" causality="output" variability="continuous" description="lateral force of the wheelset on the rails (+y), the reaction to its lateral load of eq. 18 (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 229 --><ScalarVariable name="wheelset[4].railFz" valueReference="228" causality="output" variability="continuous" description="vertical force of the wheelset on the rails, P_1 + P_2 = 2 G_s + primary forces - M_w rail.az (down positive) (wheelset 4)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 230 --><ScalarVariable name="iterations" valueReference="229" causality="output" variability="discrete" description="force iterations of the last internal step">
      <Integer/>
    </ScalarVariable>
    <!-- 231 --><ScalarVariable name="meanIterations" valueReference="230" causality="output" variability="continuous" description="mean force iterations per internal step since the start">
      <Real declaredType="Factor"/>
    </ScalarVariable>
    <!-- 232 --><ScalarVariable name="wheelset[1].rail.az" valueReference="231" causality="input" variability="continuous" description="rail vertical acceleration (down positive) under wheelset 1, along the moving wheelset (d2z/dt2 = w_tt + 2 v w_xt + v2 w_xx for a deck w(x, t)): the wheelset rides on the rail, so its mass M_w is accelerated with it">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 233 --><ScalarVariable name="wheelset[2].rail.az" valueReference="232" causality="input" variability="continuous" description="rail vertical acceleration (down positive) under wheelset 2, along the moving wheelset (d2z/dt2 = w_tt + 2 v w_xt + v2 w_xx for a deck w(x, t)): the wheelset rides on the rail, so its mass M_w is accelerated with it">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 234 --><ScalarVariable name="wheelset[3].rail.az" valueReference="233" causality="input" variability="continuous" description="rail vertical acceleration (down positive) under wheelset 3, along the moving wheelset (d2z/dt2 = w_tt + 2 v w_xt + v2 w_xx for a deck w(x, t)): the wheelset rides on the rail, so its mass M_w is accelerated with it">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 235 --><ScalarVariable name="wheelset[4].rail.az" valueReference="234" causality="input" variability="continuous" description="rail vertical acceleration (down positive) under wheelset 4, along the moving wheelset (d2z/dt2 = w_tt + 2 v w_xt + v2 w_xx for a deck w(x, t)): the wheelset rides on the rail, so its mass M_w is accelerated with it">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 236 --><ScalarVariable name="k_r" valueReference="320" causality="parameter" variability="fixed" description="lateral stiffness of the rail and its fastenings under each wheel, a Kelvin element (k_r, c_r) in series with the flange spring k0 of eq. 7 (docs/model.md, lateral rail compliance); 0: rigid rail (k_r infinite), the paper's model">
      <Real declaredType="TranslationalSpringConstant" start="0.0" min="0"/>
    </ScalarVariable>
    <!-- 237 --><ScalarVariable name="c_r" valueReference="321" causality="parameter" variability="fixed" description="lateral damping of the rail and its fastenings under each wheel, in parallel with k_r (used only when k_r &gt; 0)">
      <Real declaredType="TranslationalDampingConstant" start="0.0" min="0"/>
    </ScalarVariable>
    <!-- 238 --><ScalarVariable name="tau_max" valueReference="322" causality="parameter" variability="tunable" description="flange shear stress P_h / (c_0 h_0) beyond which the linear elastic flange of eq. 7 is outside what the paper intended: logged as a warning (about the shear yield stress of wheel steel, 520 MPa / sqrt 3); 0: no check">
      <Real declaredType="ShearModulus" start="300000000.0" min="0"/>
    </ScalarVariable>
    <!-- 239 --><ScalarVariable name="wheelset[1].rail.uy_1" valueReference="323" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 1 (+y side) of wheelset 1, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 240 --><ScalarVariable name="wheelset[1].rail.uy_2" valueReference="324" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 2 (-y side) of wheelset 1, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 241 --><ScalarVariable name="wheelset[2].rail.uy_1" valueReference="325" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 1 (+y side) of wheelset 2, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 242 --><ScalarVariable name="wheelset[2].rail.uy_2" valueReference="326" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 2 (-y side) of wheelset 2, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 243 --><ScalarVariable name="wheelset[3].rail.uy_1" valueReference="327" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 1 (+y side) of wheelset 3, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 244 --><ScalarVariable name="wheelset[3].rail.uy_2" valueReference="328" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 2 (-y side) of wheelset 3, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 245 --><ScalarVariable name="wheelset[4].rail.uy_1" valueReference="329" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 1 (+y side) of wheelset 4, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 246 --><ScalarVariable name="wheelset[4].rail.uy_2" valueReference="330" causality="output" variability="continuous" description="lateral deflection of the rail at wheel 2 (-y side) of wheelset 4, outward positive (away from the track centre), from the series element k_r, c_r; 0 on a rigid rail (k_r = 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 247 --><ScalarVariable name="minWheelLoad" valueReference="331" causality="output" variability="discrete" description="smallest vertical wheel load P_1, P_2 of any wheel at any internal step since the start (below 0: a wheel lifted, outside the paper's model)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 248 --><ScalarVariable name="maxFlangeForce" valueReference="332" causality="output" variability="discrete" description="largest flange force P_h1, P_h2 of any wheel at any internal step since the start">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 249 --><ScalarVariable name="tolerance" valueReference="300" causality="parameter" variability="fixed" description="local error tolerance of the adaptive step (max over q of h^2/12 |q''_{n+1} - q''_n|, m, or rad for the angles); 0: the paper's fixed step h">
      <Real declaredType="Length" start="0.0" min="0"/>
    </ScalarVariable>
    <!-- 250 --><ScalarVariable name="hMin" valueReference="301" causality="parameter" variability="fixed" description="smallest adaptive step (used with tolerance &gt; 0; the steps are h / 2^k, k at most 9, none below hMin)">
      <Real declaredType="Time" start="1e-06" min="0" max="0.01"/>
    </ScalarVariable>
    <!-- 251 --><ScalarVariable name="stepSize" valueReference="302" causality="output" variability="discrete" description="size of the last internal step">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 252 --><ScalarVariable name="steps" valueReference="303" causality="output" variability="discrete" description="internal steps taken since the start (accepted ones)">
      <Real declaredType="Factor"/>
    </ScalarVariable>
    <!-- 253 --><ScalarVariable name="rejectedSteps" valueReference="304" causality="output" variability="discrete" description="internal steps the adaptive step rejected and repeated smaller since the start">
      <Real declaredType="Factor"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <!-- dependencies: the inputs whose values at a communication point each output follows at once,
         before the next fmi2DoStep (direct feedthrough). The wheel-rail outputs of wheelset j depend
         on its own rail inputs (indices 93-96 for j = 1, +4 per wheelset: rail.y, rail.z, rail.vy,
         rail.vz; 232 for j = 1, +1 per wheelset: rail.az): P_1, P_2, railFz on z, vz, az; P_h1, P_h2
         on y, as do rail.uy_1, rail.uy_2 (an undamped compliant rail follows the flange at once);
         F_x1, F_x2, F_y1, F_y2, railFy on all five (the wheel loads set the friction). q, qd,
         qdd, the wheelset positions and the iteration counters are the stepper's state and depend
         on none. tests/test_dependencies.py checks this against the FMU. -->
    <Outputs>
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
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies="94 96 232"/>
      <Unknown index="182" dependencies="94 96 232"/>
      <Unknown index="183" dependencies="93"/>
      <Unknown index="184" dependencies="93"/>
      <Unknown index="185" dependencies="93 94 95 96 232"/>
      <Unknown index="186" dependencies="93 94 95 96 232"/>
      <Unknown index="187" dependencies="93 94 95 96 232"/>
      <Unknown index="188" dependencies="93 94 95 96 232"/>
      <Unknown index="189" dependencies="93 94 95 96 232"/>
      <Unknown index="190" dependencies="94 96 232"/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies="98 100 233"/>
      <Unknown index="195" dependencies="98 100 233"/>
      <Unknown index="196" dependencies="97"/>
      <Unknown index="197" dependencies="97"/>
      <Unknown index="198" dependencies="97 98 99 100 233"/>
      <Unknown index="199" dependencies="97 98 99 100 233"/>
      <Unknown index="200" dependencies="97 98 99 100 233"/>
      <Unknown index="201" dependencies="97 98 99 100 233"/>
      <Unknown index="202" dependencies="97 98 99 100 233"/>
      <Unknown index="203" dependencies="98 100 233"/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies="102 104 234"/>
      <Unknown index="208" dependencies="102 104 234"/>
      <Unknown index="209" dependencies="101"/>
      <Unknown index="210" dependencies="101"/>
      <Unknown index="211" dependencies="101 102 103 104 234"/>
      <Unknown index="212" dependencies="101 102 103 104 234"/>
      <Unknown index="213" dependencies="101 102 103 104 234"/>
      <Unknown index="214" dependencies="101 102 103 104 234"/>
      <Unknown index="215" dependencies="101 102 103 104 234"/>
      <Unknown index="216" dependencies="102 104 234"/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies="106 108 235"/>
      <Unknown index="221" dependencies="106 108 235"/>
      <Unknown index="222" dependencies="105"/>
      <Unknown index="223" dependencies="105"/>
      <Unknown index="224" dependencies="105 106 107 108 235"/>
      <Unknown index="225" dependencies="105 106 107 108 235"/>
      <Unknown index="226" dependencies="105 106 107 108 235"/>
      <Unknown index="227" dependencies="105 106 107 108 235"/>
      <Unknown index="228" dependencies="105 106 107 108 235"/>
      <Unknown index="229" dependencies="106 108 235"/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="239" dependencies="93"/>
      <Unknown index="240" dependencies="93"/>
      <Unknown index="241" dependencies="97"/>
      <Unknown index="242" dependencies="97"/>
      <Unknown index="243" dependencies="101"/>
      <Unknown index="244" dependencies="101"/>
      <Unknown index="245" dependencies="105"/>
      <Unknown index="246" dependencies="105"/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
