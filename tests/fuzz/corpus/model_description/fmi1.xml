<?xml version="1.0" encoding="UTF-8"?>
<!-- An FMI 1.0 test FMU of marops (tests/fmi/test_fmus/fmi1_test_fmu.cpp): Dahlquist1. -->
<fmiModelDescription fmiVersion="1.0" modelName="Dahlquist1" modelIdentifier="Dahlquist1"
    guid="{marops-test-Dahlquist1}"
    description="x' = k x by forward Euler over each communication step, from x(0) = x0"
    generationTool="marops tests" variableNamingConvention="flat" numberOfContinuousStates="1"
    numberOfEventIndicators="0">
  <UnitDefinitions>
    <BaseUnit unit="1/s"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <Type name="Rate" description="a rate of change">
      <RealType quantity="Rate" unit="1/s" min="-100" max="100"/>
    </Type>
    <Type name="Scheme">
      <EnumerationType>
        <Item name="euler" description="forward Euler"/>
        <Item name="frozen" description="x stays"/>
      </EnumerationType>
    </Type>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" description="the state">
      <Real/>
      <DirectDependency/>
    </ScalarVariable>
    <ScalarVariable name="state" valueReference="0" causality="output" alias="alias" description="x by another name">
      <Real start="9"/>
      <DirectDependency/>
    </ScalarVariable>
    <ScalarVariable name="minus_x" valueReference="0" causality="output" alias="negatedAlias">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="1" variability="parameter" description="the initial state">
      <Real start="1" fixed="true"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="internal" variability="parameter" description="the rate">
      <Real declaredType="Rate" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="0" causality="output" variability="discrete"
        description="the number of steps taken">
      <Integer start="0"/>
      <DirectDependency/>
    </ScalarVariable>
    <ScalarVariable name="fail_at_step" valueReference="1" variability="parameter"
        description="the step whose doStep returns fmiError (0: none)">
      <Integer start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="scheme" valueReference="2" variability="parameter" description="how x moves">
      <Enumeration declaredType="Scheme" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="log_length" valueReference="3" variability="parameter"
        description="the length of a message logged at initialization (0: none)">
      <Integer start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hold" valueReference="0" causality="input" variability="discrete"
        description="while true, x stays">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="odd" valueReference="1" causality="output" variability="discrete"
        description="whether the number of steps is odd">
      <Boolean start="false"/>
      <DirectDependency/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" variability="parameter" description="named in the log">
      <String start="decay"/>
    </ScalarVariable>
    <ScalarVariable name="summary" valueReference="1" causality="output" variability="discrete"
        description="the label and the number of steps">
      <String/>
      <DirectDependency/>
    </ScalarVariable>
  </ModelVariables>
  <Implementation>
    <CoSimulation_StandAlone>
      <Capabilities canHandleVariableCommunicationStepSize="true" canHandleEvents="false" canRejectSteps="false"
          canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
          canSignalEvents="false" canBeInstantiatedOnlyOncePerProcess="false"
          canNotUseMemoryManagementFunctions="true"/>
    </CoSimulation_StandAlone>
  </Implementation>
</fmiModelDescription>
