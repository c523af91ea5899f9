<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Probe" guid="{77b39353-b4bf-656f-8cce-dee6d8be0522}" description="framework test fixture" generationTool="telecosim fmu_api" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="probe" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" />
    <Category name="logStatusWarning" />
    <Category name="logStatusDiscard" />
    <Category name="logStatusError" />
    <Category name="logStatusFatal" />
    <Category name="logCalls" />
    <Category name="logAll" />
  </LogCategories>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u.0" valueReference="0" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u.1" valueReference="1" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u.2" valueReference="2" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="u.3" valueReference="3" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u.4" valueReference="4" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="u.5" valueReference="5" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="u.6" valueReference="6" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="u.7" valueReference="7" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="u.8" valueReference="8" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="u.9" valueReference="9" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="u.10" valueReference="10" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="u.11" valueReference="11" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="u.12" valueReference="12" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="u.13" valueReference="13" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="u.14" valueReference="14" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="u.15" valueReference="15" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="u.16" valueReference="16" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u.17" valueReference="17" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="u.18" valueReference="18" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="u.19" valueReference="19" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="u.20" valueReference="20" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="u.21" valueReference="21" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="u.22" valueReference="22" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="u.23" valueReference="23" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="u.24" valueReference="24" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="u.25" valueReference="25" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="u.26" valueReference="26" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="u.27" valueReference="27" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="u.28" valueReference="28" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="u.29" valueReference="29" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="u.30" valueReference="30" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="u.31" valueReference="31" description="copied to y" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="y.0" valueReference="32" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="y.1" valueReference="33" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="y.2" valueReference="34" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="y.3" valueReference="35" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="y.4" valueReference="36" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="y.5" valueReference="37" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="y.6" valueReference="38" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="y.7" valueReference="39" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="y.8" valueReference="40" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="y.9" valueReference="41" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="y.10" valueReference="42" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="y.11" valueReference="43" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="y.12" valueReference="44" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="y.13" valueReference="45" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="y.14" valueReference="46" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="y.15" valueReference="47" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="y.16" valueReference="48" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="y.17" valueReference="49" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="y.18" valueReference="50" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="y.19" valueReference="51" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="y.20" valueReference="52" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="y.21" valueReference="53" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="y.22" valueReference="54" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="y.23" valueReference="55" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="y.24" valueReference="56" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="y.25" valueReference="57" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="y.26" valueReference="58" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="y.27" valueReference="59" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="y.28" valueReference="60" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="y.29" valueReference="61" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="y.30" valueReference="62" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="y.31" valueReference="63" description="u of the previous step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="cmd" valueReference="100" description="bounded input" causality="input" variability="continuous">
      <Real start="0" unit="1" min="-1" max="1" />
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="tunable_gain" valueReference="101" description="gain on cmd" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="fixed_param" valueReference="102" description="fixed parameter" causality="parameter" variability="fixed" initial="exact">
      <Real start="3" unit="m" />
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="calculated" valueReference="103" description="2 * fixed_param" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="time" valueReference="104" description="end of the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="s" />
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="integral" valueReference="105" description="integral of tunable_gain * cmd" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="count" valueReference="0" description="steps taken" causality="output" variability="discrete" initial="exact">
      <Integer start="0" />
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="int_limit" valueReference="1" description="bounded integer" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10" />
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="request_discard" valueReference="0" description="discard the next step" causality="input" variability="discrete">
      <Boolean start="false" />
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="request_throw" valueReference="1" description="throw in the next step" causality="input" variability="discrete">
      <Boolean start="false" />
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="flag" valueReference="2" description="toggles every step" causality="output" variability="discrete" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="label" valueReference="0" description="free text" causality="parameter" variability="fixed" initial="exact">
      <String start="probe" />
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="resource_directory" valueReference="1" description="the decoded fmuResourceLocation" causality="output" variability="discrete" initial="calculated">
      <String />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" />
      <Unknown index="34" />
      <Unknown index="35" />
      <Unknown index="36" />
      <Unknown index="37" />
      <Unknown index="38" />
      <Unknown index="39" />
      <Unknown index="40" />
      <Unknown index="41" />
      <Unknown index="42" />
      <Unknown index="43" />
      <Unknown index="44" />
      <Unknown index="45" />
      <Unknown index="46" />
      <Unknown index="47" />
      <Unknown index="48" />
      <Unknown index="49" />
      <Unknown index="50" />
      <Unknown index="51" />
      <Unknown index="52" />
      <Unknown index="53" />
      <Unknown index="54" />
      <Unknown index="55" />
      <Unknown index="56" />
      <Unknown index="57" />
      <Unknown index="58" />
      <Unknown index="59" />
      <Unknown index="60" />
      <Unknown index="61" />
      <Unknown index="62" />
      <Unknown index="63" />
      <Unknown index="64" />
      <Unknown index="69" />
      <Unknown index="70" />
      <Unknown index="71" />
      <Unknown index="75" />
      <Unknown index="77" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" />
      <Unknown index="34" />
      <Unknown index="35" />
      <Unknown index="36" />
      <Unknown index="37" />
      <Unknown index="38" />
      <Unknown index="39" />
      <Unknown index="40" />
      <Unknown index="41" />
      <Unknown index="42" />
      <Unknown index="43" />
      <Unknown index="44" />
      <Unknown index="45" />
      <Unknown index="46" />
      <Unknown index="47" />
      <Unknown index="48" />
      <Unknown index="49" />
      <Unknown index="50" />
      <Unknown index="51" />
      <Unknown index="52" />
      <Unknown index="53" />
      <Unknown index="54" />
      <Unknown index="55" />
      <Unknown index="56" />
      <Unknown index="57" />
      <Unknown index="58" />
      <Unknown index="59" />
      <Unknown index="60" />
      <Unknown index="61" />
      <Unknown index="62" />
      <Unknown index="63" />
      <Unknown index="64" />
      <Unknown index="68" />
      <Unknown index="69" />
      <Unknown index="70" />
      <Unknown index="77" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
