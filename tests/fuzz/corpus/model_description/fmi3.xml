<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Seed3" instantiationToken="{marops-fuzz-seed-3}">
  <CoSimulation modelIdentifier="Seed3" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" causality="output" variability="continuous" initial="exact" start="1" unit="m"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="-1" min="-10" max="0"/>
    <Int32 name="n" valueReference="3" causality="input" start="2"/>
    <Boolean name="on" valueReference="4" causality="input" start="true"/>
    <Float32 name="v" valueReference="5" causality="output" variability="continuous">
      <Dimension start="3"/>
    </Float32>
    <String name="label" valueReference="6" causality="parameter" variability="fixed"><Start value="a"/></String>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
