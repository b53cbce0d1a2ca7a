<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Resource"
  guid="{d41f7c09-5e2b-4a86-b3c7-1f0e9a6d2c58}"
  description="Reads one number from resources/value.txt at instantiation (through fmuResourceLocation) and outputs it; refuses to instantiate, logging the file it could not read, if the file is missing or holds no number; conformance test FMU after the Modelica Reference FMU Resource"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="Resource"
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

  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.25"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="value" valueReference="0" causality="output" variability="discrete"
                    description="The number in resources/value.txt (the first line that is not blank or a # comment)">
      <Real/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
