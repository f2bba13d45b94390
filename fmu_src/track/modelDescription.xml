<?xml version="1.0" encoding="UTF-8"?>
<!-- The interface of the Track FMU (fmu_src/track): spectra and coefficients in docs/model.md, wavelengths
     3-150 m by default (EN 13848-1 ranges D1-D3).
     Written by fmu_src/tools/gen_partner_md.py: edit the script, not this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="Track" guid="{3d8ee105-7559-4c08-a52e-6684e4ebf97d}"
  description="Track irregularities (alignment, level, cross-level) from the German high-speed track spectra as a reproducible sum of harmonics, seen by the four wheelsets of one vehicle"
  author="railfmu developers" version="0.1.0" license="MIT" generationTool="railfmu" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Track" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="fmu_core.c"/>
      <File name="fmi2_cs.c"/>
      <File name="model.c"/>
      <File name="track_irreg.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time"><Real quantity="time" unit="s"/></SimpleType>
    <SimpleType name="Length"><Real quantity="length" unit="m"/></SimpleType>
    <SimpleType name="Velocity"><Real quantity="velocity" unit="m/s"/></SimpleType>
    <SimpleType name="Acceleration"><Real quantity="acceleration" unit="m/s2"/></SimpleType>
    <SimpleType name="Angle"><Real quantity="angle" unit="rad"/></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: invalid arguments and parameters, calling sequence"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logEvents" description="events (none are logged by this model)"/>
    <Category name="logAll" description="everything, including calls"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="spectrum" valueReference="1" causality="parameter" variability="fixed" description="German high-speed track spectrum: 0 none (outputs = base inputs), 1 low disturbance, 2 high disturbance">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="seed" valueReference="2" causality="parameter" variability="fixed" description="seed of the random phases: the same seed gives the same track">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="lambdaMin" valueReference="3" causality="parameter" variability="fixed" description="shortest wavelength of the realisation">
      <Real declaredType="Length" start="3.0" min="0.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="lambdaMax" valueReference="4" causality="parameter" variability="fixed" description="longest wavelength of the realisation">
      <Real declaredType="Length" start="150.0" min="0.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="nHarmonics" valueReference="5" causality="parameter" variability="fixed" description="harmonics per profile, equally spaced in wavenumber over [2 pi/lambdaMax, 2 pi/lambdaMin]">
      <Integer start="2048" min="1" max="4096"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="b" valueReference="6" causality="parameter" variability="fixed" description="half the rail gauge, in the cross-level spectrum">
      <Real declaredType="Length" start="0.75" min="0.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="samplesPerLambda" valueReference="7" causality="parameter" variability="fixed" description="grid points per lambdaMin on which the outputs are interpolated (cubic Hermite on exact values and slopes); 0: the exact sum at every position (slower)">
      <Integer start="32" min="0" max="1024"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="v" valueReference="8" causality="parameter" variability="tunable" description="speed of the wheelsets along the track: positions are advanced at v over a step, rail rates are v times the slope">
      <Real declaredType="Velocity" displayUnit="km/h" start="69.44444444444444" min="-200.0" max="200.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="wheelset[1].x" valueReference="9" causality="input" variability="continuous" description="position of wheelset 1 along the track">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="wheelset[1].base.y" valueReference="10" causality="input" variability="continuous" description="lateral rail position of the supporting structure under wheelset 1 (e.g. a bridge), added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="wheelset[1].base.z" valueReference="11" causality="input" variability="continuous" description="vertical rail position (down) of the supporting structure under wheelset 1, added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="wheelset[1].base.vy" valueReference="12" causality="input" variability="continuous" description="rate of wheelset[1].base.y, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="wheelset[1].base.vz" valueReference="13" causality="input" variability="continuous" description="rate of wheelset[1].base.z, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="wheelset[2].x" valueReference="14" causality="input" variability="continuous" description="position of wheelset 2 along the track">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="wheelset[2].base.y" valueReference="15" causality="input" variability="continuous" description="lateral rail position of the supporting structure under wheelset 2 (e.g. a bridge), added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="wheelset[2].base.z" valueReference="16" causality="input" variability="continuous" description="vertical rail position (down) of the supporting structure under wheelset 2, added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="wheelset[2].base.vy" valueReference="17" causality="input" variability="continuous" description="rate of wheelset[2].base.y, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="wheelset[2].base.vz" valueReference="18" causality="input" variability="continuous" description="rate of wheelset[2].base.z, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="wheelset[3].x" valueReference="19" causality="input" variability="continuous" description="position of wheelset 3 along the track">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="wheelset[3].base.y" valueReference="20" causality="input" variability="continuous" description="lateral rail position of the supporting structure under wheelset 3 (e.g. a bridge), added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="wheelset[3].base.z" valueReference="21" causality="input" variability="continuous" description="vertical rail position (down) of the supporting structure under wheelset 3, added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="wheelset[3].base.vy" valueReference="22" causality="input" variability="continuous" description="rate of wheelset[3].base.y, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="wheelset[3].base.vz" valueReference="23" causality="input" variability="continuous" description="rate of wheelset[3].base.z, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="wheelset[4].x" valueReference="24" causality="input" variability="continuous" description="position of wheelset 4 along the track">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="wheelset[4].base.y" valueReference="25" causality="input" variability="continuous" description="lateral rail position of the supporting structure under wheelset 4 (e.g. a bridge), added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="wheelset[4].base.z" valueReference="26" causality="input" variability="continuous" description="vertical rail position (down) of the supporting structure under wheelset 4, added">
      <Real declaredType="Length" start="0.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="wheelset[4].base.vy" valueReference="27" causality="input" variability="continuous" description="rate of wheelset[4].base.y, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="wheelset[4].base.vz" valueReference="28" causality="input" variability="continuous" description="rate of wheelset[4].base.z, added">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="wheelset[1].rail.y" valueReference="29" causality="output" variability="continuous" description="lateral rail position under wheelset 1: base + alignment irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="wheelset[1].rail.z" valueReference="30" causality="output" variability="continuous" description="vertical rail position (down positive) under wheelset 1: base + level irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="wheelset[1].rail.vy" valueReference="31" causality="output" variability="continuous" description="rate of wheelset[1].rail.y">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="wheelset[1].rail.vz" valueReference="32" causality="output" variability="continuous" description="rate of wheelset[1].rail.z">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="wheelset[1].crossLevel" valueReference="33" causality="output" variability="continuous" description="cross-level irregularity under wheelset 1, an angle as the spectrum defines it (rad): the rails' height difference is 2 b times it; not an input of RailVehicle, whose wheelsets have no roll">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="wheelset[2].rail.y" valueReference="34" causality="output" variability="continuous" description="lateral rail position under wheelset 2: base + alignment irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="wheelset[2].rail.z" valueReference="35" causality="output" variability="continuous" description="vertical rail position (down positive) under wheelset 2: base + level irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="wheelset[2].rail.vy" valueReference="36" causality="output" variability="continuous" description="rate of wheelset[2].rail.y">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="wheelset[2].rail.vz" valueReference="37" causality="output" variability="continuous" description="rate of wheelset[2].rail.z">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="wheelset[2].crossLevel" valueReference="38" causality="output" variability="continuous" description="cross-level irregularity under wheelset 2, an angle as the spectrum defines it (rad): the rails' height difference is 2 b times it; not an input of RailVehicle, whose wheelsets have no roll">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="wheelset[3].rail.y" valueReference="39" causality="output" variability="continuous" description="lateral rail position under wheelset 3: base + alignment irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="wheelset[3].rail.z" valueReference="40" causality="output" variability="continuous" description="vertical rail position (down positive) under wheelset 3: base + level irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="wheelset[3].rail.vy" valueReference="41" causality="output" variability="continuous" description="rate of wheelset[3].rail.y">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="wheelset[3].rail.vz" valueReference="42" causality="output" variability="continuous" description="rate of wheelset[3].rail.z">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="wheelset[3].crossLevel" valueReference="43" causality="output" variability="continuous" description="cross-level irregularity under wheelset 3, an angle as the spectrum defines it (rad): the rails' height difference is 2 b times it; not an input of RailVehicle, whose wheelsets have no roll">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="wheelset[4].rail.y" valueReference="44" causality="output" variability="continuous" description="lateral rail position under wheelset 4: base + alignment irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="wheelset[4].rail.z" valueReference="45" causality="output" variability="continuous" description="vertical rail position (down positive) under wheelset 4: base + level irregularity">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="wheelset[4].rail.vy" valueReference="46" causality="output" variability="continuous" description="rate of wheelset[4].rail.y">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="wheelset[4].rail.vz" valueReference="47" causality="output" variability="continuous" description="rate of wheelset[4].rail.z">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="wheelset[4].crossLevel" valueReference="48" causality="output" variability="continuous" description="cross-level irregularity under wheelset 4, an angle as the spectrum defines it (rad): the rails' height difference is 2 b times it; not an input of RailVehicle, whose wheelsets have no roll">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="wheelset[1].base.az" valueReference="49" causality="input" variability="continuous" description="vertical rail acceleration (down) of the supporting structure under the moving wheelset 1 (e.g. a bridge's load[k].az), added">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="wheelset[2].base.az" valueReference="50" causality="input" variability="continuous" description="vertical rail acceleration (down) of the supporting structure under the moving wheelset 2 (e.g. a bridge's load[k].az), added">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="wheelset[3].base.az" valueReference="51" causality="input" variability="continuous" description="vertical rail acceleration (down) of the supporting structure under the moving wheelset 3 (e.g. a bridge's load[k].az), added">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="wheelset[4].base.az" valueReference="52" causality="input" variability="continuous" description="vertical rail acceleration (down) of the supporting structure under the moving wheelset 4 (e.g. a bridge's load[k].az), added">
      <Real declaredType="Acceleration" start="0.0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="wheelset[1].rail.az" valueReference="53" causality="output" variability="continuous" description="vertical rail acceleration (down positive) under the moving wheelset 1: base + v^2 times the level irregularity's curvature">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="wheelset[2].rail.az" valueReference="54" causality="output" variability="continuous" description="vertical rail acceleration (down positive) under the moving wheelset 2: base + v^2 times the level irregularity's curvature">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="wheelset[3].rail.az" valueReference="55" causality="output" variability="continuous" description="vertical rail acceleration (down positive) under the moving wheelset 3: base + v^2 times the level irregularity's curvature">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="wheelset[4].rail.az" valueReference="56" causality="output" variability="continuous" description="vertical rail acceleration (down positive) under the moving wheelset 4: base + v^2 times the level irregularity's curvature">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies="11"/>
      <Unknown index="31" dependencies="12"/>
      <Unknown index="32" dependencies="13"/>
      <Unknown index="33" dependencies="14"/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies="16"/>
      <Unknown index="36" dependencies="17"/>
      <Unknown index="37" dependencies="18"/>
      <Unknown index="38" dependencies="19"/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="21"/>
      <Unknown index="41" dependencies="22"/>
      <Unknown index="42" dependencies="23"/>
      <Unknown index="43" dependencies="24"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="26"/>
      <Unknown index="46" dependencies="27"/>
      <Unknown index="47" dependencies="28"/>
      <Unknown index="48" dependencies="29"/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="54" dependencies="50"/>
      <Unknown index="55" dependencies="51"/>
      <Unknown index="56" dependencies="52"/>
      <Unknown index="57" dependencies="53"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30" dependencies="2 3 4 5 6 8 10 11"/>
      <Unknown index="31" dependencies="2 3 4 5 6 8 10 12"/>
      <Unknown index="32" dependencies="2 3 4 5 6 8 9 10 13"/>
      <Unknown index="33" dependencies="2 3 4 5 6 8 9 10 14"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 10"/>
      <Unknown index="35" dependencies="2 3 4 5 6 8 15 16"/>
      <Unknown index="36" dependencies="2 3 4 5 6 8 15 17"/>
      <Unknown index="37" dependencies="2 3 4 5 6 8 9 15 18"/>
      <Unknown index="38" dependencies="2 3 4 5 6 8 9 15 19"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 15"/>
      <Unknown index="40" dependencies="2 3 4 5 6 8 20 21"/>
      <Unknown index="41" dependencies="2 3 4 5 6 8 20 22"/>
      <Unknown index="42" dependencies="2 3 4 5 6 8 9 20 23"/>
      <Unknown index="43" dependencies="2 3 4 5 6 8 9 20 24"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 20"/>
      <Unknown index="45" dependencies="2 3 4 5 6 8 25 26"/>
      <Unknown index="46" dependencies="2 3 4 5 6 8 25 27"/>
      <Unknown index="47" dependencies="2 3 4 5 6 8 9 25 28"/>
      <Unknown index="48" dependencies="2 3 4 5 6 8 9 25 29"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 25"/>
      <Unknown index="54" dependencies="2 3 4 5 6 8 9 10 50"/>
      <Unknown index="55" dependencies="2 3 4 5 6 8 9 15 51"/>
      <Unknown index="56" dependencies="2 3 4 5 6 8 9 20 52"/>
      <Unknown index="57" dependencies="2 3 4 5 6 8 9 25 53"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
