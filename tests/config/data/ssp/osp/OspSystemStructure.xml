<?xml version="1.0" encoding="UTF-8"?>
<!-- ../msd.json as an OSP-IS system structure of native marops components (source="marops:TYPE", a marops extension of
     the FMU sources OSP-IS names): the same results bit for bit with a duration of 5 s (tests/config/ssp_test.cpp). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.001</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="msd" source="marops:MassSpringDamper">
      <InitialValues>
        <InitialValue variable="m"><Real value="1"/></InitialValue>
        <InitialValue variable="k"><Real value="4"/></InitialValue>
        <InitialValue variable="c"><Real value="0.4"/></InitialValue>
        <InitialValue variable="x0"><Real value="1"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="push" source="marops:SignalGenerator" stepSize="0.001">
      <InitialValues>
        <InitialValue variable="kind"><Integer value="1"/></InitialValue>
        <InitialValue variable="amplitude"><Real value="2"/></InitialValue>
        <InitialValue variable="start_time"><Real value="1"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="push" name="y"/>
      <Variable simulator="msd" name="force"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
