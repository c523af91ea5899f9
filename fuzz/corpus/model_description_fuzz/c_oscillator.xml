<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, as a third-party FMU's would be. -->
<fmiModelDescription fmiVersion="2.0" modelName="COscillator"
    guid="{5a3c1e2f-0b7d-4e8a-9c61-2f4d8e7a1b30}"
    description="undamped mass-spring in plain C" generationTool="hand"
    numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="c_oscillator" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed">
      <Real start="4" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="3" causality="parameter" variability="fixed">
      <Real start="1" unit="kg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
