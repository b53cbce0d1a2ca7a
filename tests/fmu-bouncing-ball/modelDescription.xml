<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BouncingBall"
  guid="{5e0b3c8a-91d4-4f27-a6e3-2c7d8b1f0a96}"
  description="A ball falling under gravity and bouncing with restitution e, until it rests; conformance test FMU after the Modelica Reference FMU BouncingBall (co-simulation: forward Euler at a fixed internal step of 1 ms, a state event when h &lt;= 0)"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="flat"
  numberOfEventIndicators="1">

  <CoSimulation
    modelIdentifier="BouncingBall"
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

  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Informational messages from the model"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="h" valueReference="0" causality="output" variability="continuous" initial="exact"
                    description="Position of the ball">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="exact"
                    description="Velocity of the ball">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="g" valueReference="2" causality="parameter" variability="fixed"
                    description="Gravity acting on the ball (0 once it rests)">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="e" valueReference="3" causality="parameter" variability="fixed"
                    description="Coefficient of restitution">
      <Real min="0.0" start="0.7"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="v_min" valueReference="4" causality="parameter" variability="fixed"
                    description="Velocity below which the ball stops bouncing">
      <Real unit="m/s" min="0.0" start="0.1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
