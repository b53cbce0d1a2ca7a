<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Stair"
  guid="{3c1e8a52-7f4d-4a0b-9e61-5d2b8c0f7a13}"
  description="A counter that steps up by one at every whole second and ends the simulation itself once it reaches terminate_at; conformance test FMU after the Modelica Reference FMU Stair"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="Stair"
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

  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.2"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="terminate_at" valueReference="0" causality="parameter" variability="fixed"
                    description="The step after counter reaches this value ends the simulation (fmi2Discard, fmi2Terminated = true)">
      <Integer min="1" start="10"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="counter" valueReference="1" causality="output" variability="discrete" initial="exact"
                    description="1 at the start time, one more at every whole second after it">
      <Integer start="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
