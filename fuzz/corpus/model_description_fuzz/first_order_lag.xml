<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FirstOrderLag" guid="{7aa871cb-e813-1048-b338-a3e9519da7cd}" description="tau*dy/dt + y = gain*u with zero-order-hold input, stepped exactly" author="telecosim" version="1.0" generationTool="telecosim fmu_api" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="first_order_lag" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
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
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01" />
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" description="input, held over each communication step" causality="input" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y" valueReference="1" description="output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" />
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tau_s" valueReference="2" description="time constant" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="s" min="1e-09" />
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="gain" valueReference="3" description="static gain" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="y0" valueReference="4" description="output at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="step_count" valueReference="0" description="communication steps taken since initialisation" causality="output" variability="discrete" initial="exact">
      <Integer start="0" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" />
      <Unknown index="6" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
