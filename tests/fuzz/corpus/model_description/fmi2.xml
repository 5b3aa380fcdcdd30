<?xml version="1.0" encoding="UTF-8"?>
<!-- A test FMU of marops (tests/fmi/test_fmus/test_fmu.cpp): Segfault. -->
<fmiModelDescription fmiVersion="2.0" modelName="Segfault" guid="{marops-test-Segfault}"
    description="x' = k sin(x) + u by forward Euler; misbehaves in doStep from fail_at_s on (but the well-behaved one)"
    generationTool="marops tests" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Segfault" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"
        description="the state">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="the input">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed" description="the gain">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fail_at_s" valueReference="3" causality="parameter" variability="fixed"
        description="the time from which doStep misbehaves">
      <Real start="0.5" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="0" causality="output" variability="discrete" initial="exact"
        description="the number of steps taken">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="odd" valueReference="0" causality="output" variability="discrete" initial="exact"
        description="whether the number of steps is odd">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns/>
  </ModelStructure>
</fmiModelDescription>
