<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Feedthrough"
  guid="{9b2d4e71-0c3a-4f58-8e16-7a5c2b9d0e44}"
  description="Every input straight to an output of the same type (Real, Integer, Boolean, String), each combined with a parameter of that type; conformance test FMU after the Modelica Reference FMU Feedthrough"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="Feedthrough"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <LogCategories>
    <Category name="logEvents" description="Informational messages from the model"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.5"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="real_offset" valueReference="0" causality="parameter" variability="fixed"
                    description="Added to real_input">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="integer_offset" valueReference="1" causality="parameter" variability="fixed"
                    description="Added to integer_input (an overflowing sum is an error)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="boolean_invert" valueReference="2" causality="parameter" variability="fixed"
                    description="If true, boolean_output is the negation of boolean_input">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="string_prefix" valueReference="3" causality="parameter" variability="fixed"
                    description="Put in front of string_input">
      <String start=""/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="real_input" valueReference="4" causality="input" variability="continuous">
      <Real start="0.1"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="integer_input" valueReference="5" causality="input" variability="discrete">
      <Integer start="-3"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="boolean_input" valueReference="6" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="string_input" valueReference="7" causality="input" variability="discrete">
      <String start="feed, &quot;through&quot;"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="real_output" valueReference="8" causality="output" variability="continuous"
                    description="real_input + real_offset">
      <Real/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="integer_output" valueReference="9" causality="output" variability="discrete"
                    description="integer_input + integer_offset">
      <Integer/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="boolean_output" valueReference="10" causality="output" variability="discrete"
                    description="boolean_input, negated if boolean_invert">
      <Boolean/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="string_output" valueReference="11" causality="output" variability="discrete"
                    description="string_prefix followed by string_input">
      <String/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="8" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="2 6" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="3 7" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="4 8" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
