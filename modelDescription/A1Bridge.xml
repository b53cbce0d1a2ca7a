<?xml version="1.0" encoding="UTF-8"?>
<!-- A1Bridge: the hardware swap-in for A1Plant. The source of truth for the FMU's interface:
     fmu-plant/fmu-bridge/build.rs generates its Rust variable table from this file. It has every
     input and output of A1Plant (same names, types and units: replacing Plant by A1Bridge.fmu
     passes the interface check); what only a simulation knows is estimated or documented as
     constant (see the descriptions). Change the guid whenever the interface changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="A1Bridge"
  guid="{7b3f0c52-5e0d-4c8e-9a51-0a1b2d14e016}"
  description="Bridge to a Unitree A1 over its low-level UDP interface (unitree_legged_sdk 3.2 LowCmd/LowState): the A1Plant interface, with the base state from a Kalman filter (IMU + stance-leg kinematics), contact from the foot force sensors, a link watchdog and command limits"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="A1Bridge"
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
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/m1.5"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="s/m"><BaseUnit s="1" m="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Informational messages from the model"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="stone_count" valueReference="0" causality="parameter" variability="fixed"
                    description="Stones in the map the estimator knows (stone[i]: the course as the scenario gives it)">
      <Integer start="1" min="1" max="32"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="stone[0].x" valueReference="0" causality="parameter" variability="fixed"
                    description="Stone 0: x of its rear (left) edge">
      <Real unit="m" start="-0.5"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="stone[0].length" valueReference="1" causality="parameter" variability="fixed"
                    description="Stone 0: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="1.5" min="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="stone[0].height" valueReference="2" causality="parameter" variability="fixed"
                    description="Stone 0: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="stone[1].x" valueReference="3" causality="parameter" variability="fixed"
                    description="Stone 1: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="stone[1].length" valueReference="4" causality="parameter" variability="fixed"
                    description="Stone 1: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="stone[1].height" valueReference="5" causality="parameter" variability="fixed"
                    description="Stone 1: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="stone[2].x" valueReference="6" causality="parameter" variability="fixed"
                    description="Stone 2: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="stone[2].length" valueReference="7" causality="parameter" variability="fixed"
                    description="Stone 2: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="stone[2].height" valueReference="8" causality="parameter" variability="fixed"
                    description="Stone 2: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="stone[3].x" valueReference="9" causality="parameter" variability="fixed"
                    description="Stone 3: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="stone[3].length" valueReference="10" causality="parameter" variability="fixed"
                    description="Stone 3: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="stone[3].height" valueReference="11" causality="parameter" variability="fixed"
                    description="Stone 3: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="stone[4].x" valueReference="12" causality="parameter" variability="fixed"
                    description="Stone 4: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="stone[4].length" valueReference="13" causality="parameter" variability="fixed"
                    description="Stone 4: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="stone[4].height" valueReference="14" causality="parameter" variability="fixed"
                    description="Stone 4: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="stone[5].x" valueReference="15" causality="parameter" variability="fixed"
                    description="Stone 5: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="stone[5].length" valueReference="16" causality="parameter" variability="fixed"
                    description="Stone 5: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="stone[5].height" valueReference="17" causality="parameter" variability="fixed"
                    description="Stone 5: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="stone[6].x" valueReference="18" causality="parameter" variability="fixed"
                    description="Stone 6: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="stone[6].length" valueReference="19" causality="parameter" variability="fixed"
                    description="Stone 6: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="stone[6].height" valueReference="20" causality="parameter" variability="fixed"
                    description="Stone 6: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="stone[7].x" valueReference="21" causality="parameter" variability="fixed"
                    description="Stone 7: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="stone[7].length" valueReference="22" causality="parameter" variability="fixed"
                    description="Stone 7: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="stone[7].height" valueReference="23" causality="parameter" variability="fixed"
                    description="Stone 7: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="stone[8].x" valueReference="24" causality="parameter" variability="fixed"
                    description="Stone 8: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="stone[8].length" valueReference="25" causality="parameter" variability="fixed"
                    description="Stone 8: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="stone[8].height" valueReference="26" causality="parameter" variability="fixed"
                    description="Stone 8: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="stone[9].x" valueReference="27" causality="parameter" variability="fixed"
                    description="Stone 9: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="stone[9].length" valueReference="28" causality="parameter" variability="fixed"
                    description="Stone 9: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="stone[9].height" valueReference="29" causality="parameter" variability="fixed"
                    description="Stone 9: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="stone[10].x" valueReference="30" causality="parameter" variability="fixed"
                    description="Stone 10: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="stone[10].length" valueReference="31" causality="parameter" variability="fixed"
                    description="Stone 10: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="stone[10].height" valueReference="32" causality="parameter" variability="fixed"
                    description="Stone 10: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="stone[11].x" valueReference="33" causality="parameter" variability="fixed"
                    description="Stone 11: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="stone[11].length" valueReference="34" causality="parameter" variability="fixed"
                    description="Stone 11: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="stone[11].height" valueReference="35" causality="parameter" variability="fixed"
                    description="Stone 11: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="stone[12].x" valueReference="36" causality="parameter" variability="fixed"
                    description="Stone 12: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="stone[12].length" valueReference="37" causality="parameter" variability="fixed"
                    description="Stone 12: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="stone[12].height" valueReference="38" causality="parameter" variability="fixed"
                    description="Stone 12: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="stone[13].x" valueReference="39" causality="parameter" variability="fixed"
                    description="Stone 13: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="stone[13].length" valueReference="40" causality="parameter" variability="fixed"
                    description="Stone 13: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="stone[13].height" valueReference="41" causality="parameter" variability="fixed"
                    description="Stone 13: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="stone[14].x" valueReference="42" causality="parameter" variability="fixed"
                    description="Stone 14: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="stone[14].length" valueReference="43" causality="parameter" variability="fixed"
                    description="Stone 14: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="stone[14].height" valueReference="44" causality="parameter" variability="fixed"
                    description="Stone 14: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="stone[15].x" valueReference="45" causality="parameter" variability="fixed"
                    description="Stone 15: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="stone[15].length" valueReference="46" causality="parameter" variability="fixed"
                    description="Stone 15: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="stone[15].height" valueReference="47" causality="parameter" variability="fixed"
                    description="Stone 15: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="stone[16].x" valueReference="48" causality="parameter" variability="fixed"
                    description="Stone 16: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="stone[16].length" valueReference="49" causality="parameter" variability="fixed"
                    description="Stone 16: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="stone[16].height" valueReference="50" causality="parameter" variability="fixed"
                    description="Stone 16: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="stone[17].x" valueReference="51" causality="parameter" variability="fixed"
                    description="Stone 17: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="stone[17].length" valueReference="52" causality="parameter" variability="fixed"
                    description="Stone 17: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="stone[17].height" valueReference="53" causality="parameter" variability="fixed"
                    description="Stone 17: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="stone[18].x" valueReference="54" causality="parameter" variability="fixed"
                    description="Stone 18: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="stone[18].length" valueReference="55" causality="parameter" variability="fixed"
                    description="Stone 18: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="stone[18].height" valueReference="56" causality="parameter" variability="fixed"
                    description="Stone 18: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="stone[19].x" valueReference="57" causality="parameter" variability="fixed"
                    description="Stone 19: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="stone[19].length" valueReference="58" causality="parameter" variability="fixed"
                    description="Stone 19: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="stone[19].height" valueReference="59" causality="parameter" variability="fixed"
                    description="Stone 19: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="stone[20].x" valueReference="60" causality="parameter" variability="fixed"
                    description="Stone 20: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="stone[20].length" valueReference="61" causality="parameter" variability="fixed"
                    description="Stone 20: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="stone[20].height" valueReference="62" causality="parameter" variability="fixed"
                    description="Stone 20: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="stone[21].x" valueReference="63" causality="parameter" variability="fixed"
                    description="Stone 21: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="stone[21].length" valueReference="64" causality="parameter" variability="fixed"
                    description="Stone 21: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="stone[21].height" valueReference="65" causality="parameter" variability="fixed"
                    description="Stone 21: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="stone[22].x" valueReference="66" causality="parameter" variability="fixed"
                    description="Stone 22: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="stone[22].length" valueReference="67" causality="parameter" variability="fixed"
                    description="Stone 22: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="stone[22].height" valueReference="68" causality="parameter" variability="fixed"
                    description="Stone 22: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="stone[23].x" valueReference="69" causality="parameter" variability="fixed"
                    description="Stone 23: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="stone[23].length" valueReference="70" causality="parameter" variability="fixed"
                    description="Stone 23: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="stone[23].height" valueReference="71" causality="parameter" variability="fixed"
                    description="Stone 23: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="stone[24].x" valueReference="72" causality="parameter" variability="fixed"
                    description="Stone 24: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="stone[24].length" valueReference="73" causality="parameter" variability="fixed"
                    description="Stone 24: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="stone[24].height" valueReference="74" causality="parameter" variability="fixed"
                    description="Stone 24: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="stone[25].x" valueReference="75" causality="parameter" variability="fixed"
                    description="Stone 25: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="stone[25].length" valueReference="76" causality="parameter" variability="fixed"
                    description="Stone 25: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="stone[25].height" valueReference="77" causality="parameter" variability="fixed"
                    description="Stone 25: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="stone[26].x" valueReference="78" causality="parameter" variability="fixed"
                    description="Stone 26: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="stone[26].length" valueReference="79" causality="parameter" variability="fixed"
                    description="Stone 26: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="stone[26].height" valueReference="80" causality="parameter" variability="fixed"
                    description="Stone 26: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="stone[27].x" valueReference="81" causality="parameter" variability="fixed"
                    description="Stone 27: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="stone[27].length" valueReference="82" causality="parameter" variability="fixed"
                    description="Stone 27: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="stone[27].height" valueReference="83" causality="parameter" variability="fixed"
                    description="Stone 27: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="stone[28].x" valueReference="84" causality="parameter" variability="fixed"
                    description="Stone 28: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="stone[28].length" valueReference="85" causality="parameter" variability="fixed"
                    description="Stone 28: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="stone[28].height" valueReference="86" causality="parameter" variability="fixed"
                    description="Stone 28: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="stone[29].x" valueReference="87" causality="parameter" variability="fixed"
                    description="Stone 29: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="stone[29].length" valueReference="88" causality="parameter" variability="fixed"
                    description="Stone 29: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="stone[29].height" valueReference="89" causality="parameter" variability="fixed"
                    description="Stone 29: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="stone[30].x" valueReference="90" causality="parameter" variability="fixed"
                    description="Stone 30: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="stone[30].length" valueReference="91" causality="parameter" variability="fixed"
                    description="Stone 30: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="stone[30].height" valueReference="92" causality="parameter" variability="fixed"
                    description="Stone 30: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="stone[31].x" valueReference="93" causality="parameter" variability="fixed"
                    description="Stone 31: x of its rear (left) edge">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="stone[31].length" valueReference="94" causality="parameter" variability="fixed"
                    description="Stone 31: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="stone[31].height" valueReference="95" causality="parameter" variability="fixed"
                    description="Stone 31: z of its top face">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="init_on_first_stone" valueReference="0" causality="parameter" variability="fixed"
                    description="true: the estimator starts with the feet centred on stone 0; false: with the trunk at init_x">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="init_x" valueReference="114" causality="parameter" variability="fixed"
                    description="Estimator start: trunk-origin x when init_on_first_stone is false">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="tau_front_hip" valueReference="117" causality="input" variability="continuous"
                    description="Torque command of each front hip motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="tau_front_knee" valueReference="118" causality="input" variability="continuous"
                    description="Torque command of each front knee motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="tau_rear_hip" valueReference="119" causality="input" variability="continuous"
                    description="Torque command of each rear hip motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="tau_rear_knee" valueReference="120" causality="input" variability="continuous"
                    description="Torque command of each rear knee motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="base_x" valueReference="121" causality="output" variability="continuous"
                    description="Trunk-origin x: Kalman filter estimate (IMU + stance-leg kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="base_z" valueReference="122" causality="output" variability="continuous"
                    description="Trunk-origin z: Kalman filter estimate">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="base_pitch" valueReference="123" causality="output" variability="continuous"
                    description="Trunk pitch from the IMU quaternion (positive nose down)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="base_vx" valueReference="124" causality="output" variability="continuous"
                    description="Trunk-origin x velocity: Kalman filter estimate">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="base_vz" valueReference="125" causality="output" variability="continuous"
                    description="Trunk-origin z velocity: Kalman filter estimate">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="base_pitch_rate" valueReference="126" causality="output" variability="continuous"
                    description="Pitch rate: IMU gyroscope y">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="q_front_hip" valueReference="127" causality="output" variability="continuous"
                    description="Joint angle: mean of the left and right motor encoders">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="q_front_knee" valueReference="128" causality="output" variability="continuous"
                    description="Joint angle: mean of the left and right motor encoders">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="q_rear_hip" valueReference="129" causality="output" variability="continuous"
                    description="Joint angle: mean of the left and right motor encoders">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="q_rear_knee" valueReference="130" causality="output" variability="continuous"
                    description="Joint angle: mean of the left and right motor encoders">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="dq_front_hip" valueReference="131" causality="output" variability="continuous"
                    description="Joint rate: mean of the left and right motors">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="dq_front_knee" valueReference="132" causality="output" variability="continuous"
                    description="Joint rate: mean of the left and right motors">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="dq_rear_hip" valueReference="133" causality="output" variability="continuous"
                    description="Joint rate: mean of the left and right motors">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="dq_rear_knee" valueReference="134" causality="output" variability="continuous"
                    description="Joint rate: mean of the left and right motors">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="foot_front_x" valueReference="135" causality="output" variability="continuous"
                    description="front foot centre x in the world (estimated trunk + leg kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="foot_front_z" valueReference="136" causality="output" variability="continuous"
                    description="front foot centre z in the world (estimated trunk + leg kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="foot_rear_x" valueReference="137" causality="output" variability="continuous"
                    description="rear foot centre x in the world (estimated trunk + leg kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="foot_rear_z" valueReference="138" causality="output" variability="continuous"
                    description="rear foot centre z in the world (estimated trunk + leg kinematics)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="foot_front_vx" valueReference="139" causality="output" variability="continuous"
                    description="front foot centre velocity x (estimated trunk + leg kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="foot_front_vz" valueReference="140" causality="output" variability="continuous"
                    description="front foot centre velocity z (estimated trunk + leg kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="foot_rear_vx" valueReference="141" causality="output" variability="continuous"
                    description="rear foot centre velocity x (estimated trunk + leg kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="foot_rear_vz" valueReference="142" causality="output" variability="continuous"
                    description="rear foot centre velocity z (estimated trunk + leg kinematics)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="contact_front" valueReference="1" causality="output" variability="discrete"
                    description="Front feet in contact: foot force sensors (left + right) with thresholds and hysteresis">
      <Boolean/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="contact_rear" valueReference="2" causality="output" variability="discrete"
                    description="Rear feet in contact: foot force sensors with thresholds and hysteresis">
      <Boolean/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="force_front_x" valueReference="143" causality="output" variability="continuous"
                    description="Ground force on the front feet, world x: quasi-static estimate from the motor torques (0 out of contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="force_front_z" valueReference="144" causality="output" variability="continuous"
                    description="Ground force on the front feet, world z: quasi-static estimate from the motor torques (0 out of contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="force_rear_x" valueReference="145" causality="output" variability="continuous"
                    description="Ground force on the rear feet, world x: quasi-static estimate from the motor torques (0 out of contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="force_rear_z" valueReference="146" causality="output" variability="continuous"
                    description="Ground force on the rear feet, world z: quasi-static estimate from the motor torques (0 out of contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="stone_front" valueReference="1" causality="output" variability="discrete"
                    description="Stone of the bridge map under the estimated front foot while in contact, -1 otherwise">
      <Integer/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="stone_rear" valueReference="2" causality="output" variability="discrete"
                    description="Stone of the bridge map under the estimated rear foot while in contact, -1 otherwise">
      <Integer/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="imu_pitch" valueReference="147" causality="output" variability="continuous"
                    description="IMU pitch">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="imu_pitch_rate" valueReference="148" causality="output" variability="continuous"
                    description="IMU gyro about +y">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="imu_acc_x" valueReference="149" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame x (specific force)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="imu_acc_z" valueReference="150" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame z (specific force; +9.81 at rest)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="com_x" valueReference="151" causality="output" variability="continuous"
                    description="Whole-body CoM x (from the estimate)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="com_z" valueReference="152" causality="output" variability="continuous"
                    description="Whole-body CoM z (from the estimate)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="com_vx" valueReference="153" causality="output" variability="continuous"
                    description="Whole-body CoM velocity x (from the estimate)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="com_vz" valueReference="154" causality="output" variability="continuous"
                    description="Whole-body CoM velocity z (from the estimate)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="tau_applied_front_hip" valueReference="155" causality="output" variability="continuous"
                    description="Motor torque estimate (tauEst), mean of the left and right front hip motors">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="tau_applied_front_knee" valueReference="156" causality="output" variability="continuous"
                    description="Motor torque estimate (tauEst), mean of the left and right front knee motors">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="tau_applied_rear_hip" valueReference="157" causality="output" variability="continuous"
                    description="Motor torque estimate (tauEst), mean of the left and right rear hip motors">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="tau_applied_rear_knee" valueReference="158" causality="output" variability="continuous"
                    description="Motor torque estimate (tauEst), mean of the left and right rear knee motors">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="collision" valueReference="3" causality="output" variability="discrete"
                    description="Always false: a robot has no sensor for a knee or the trunk touching a stone">
      <Boolean/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="fallen" valueReference="4" causality="output" variability="discrete"
                    description="Latched: |pitch| beyond 90 deg or the estimated trunk below the lowest stone top">
      <Boolean/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="max_penetration" valueReference="159" causality="output" variability="continuous"
                    description="Always 0: no sensor for it on a robot">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="q_des_front_hip" valueReference="160" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="q_des_front_knee" valueReference="161" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="q_des_rear_hip" valueReference="162" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="q_des_rear_knee" valueReference="163" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="dq_des_front_hip" valueReference="164" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="dq_des_front_knee" valueReference="165" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="dq_des_rear_hip" valueReference="166" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="dq_des_rear_knee" valueReference="167" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="kp_front_hip" valueReference="168" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="kp_front_knee" valueReference="169" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="kp_rear_hip" valueReference="170" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="kp_rear_knee" valueReference="171" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="kd_front_hip" valueReference="172" causality="input" variability="continuous"
                    description="Joint PD damping of each front hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="kd_front_knee" valueReference="173" causality="input" variability="continuous"
                    description="Joint PD damping of each front knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="kd_rear_hip" valueReference="174" causality="input" variability="continuous"
                    description="Joint PD damping of each rear hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="kd_rear_knee" valueReference="175" causality="input" variability="continuous"
                    description="Joint PD damping of each rear knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="robot_address" valueReference="1" causality="parameter" variability="fixed"
                    description="The robot (or a1-emulator): host:port of its low-level UDP server; a real A1 is 192.168.123.10:8007">
      <String start="127.0.0.1:8007"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="local_address" valueReference="2" causality="parameter" variability="fixed"
                    description="The bridge socket: host:port to bind (port 0: any free port; the SDK binds 8080 on the robot network)">
      <String start="0.0.0.0:0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="watchdog" valueReference="1001" causality="parameter" variability="fixed"
                    description="No valid state for longer than this (wall clock): damping mode, and fmi2DoStep returns fmi2Discard">
      <Real unit="s" start="0.01" min="0.001"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="connect_timeout" valueReference="1002" causality="parameter" variability="fixed"
                    description="fmi2ExitInitializationMode waits this long for the first valid state">
      <Real unit="s" start="2.0" min="0.001"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="damping_kd" valueReference="1003" causality="parameter" variability="fixed"
                    description="Kd of damping mode (tau = 0, Kp = 0) on every motor">
      <Real unit="N.m.s/rad" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="abduction_kp" valueReference="1004" causality="parameter" variability="fixed"
                    description="Joint PD stiffness holding each hip abduction motor at 0 rad">
      <Real unit="N.m/rad" start="40.0" min="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="abduction_kd" valueReference="1005" causality="parameter" variability="fixed"
                    description="Joint PD damping holding each hip abduction motor at 0 rad">
      <Real unit="N.m.s/rad" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="torque_limit" valueReference="1006" causality="parameter" variability="fixed"
                    description="Per-motor torque command limit enforced before sending (the A1 motor limit)">
      <Real unit="N.m" start="33.5" min="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="speed_limit" valueReference="1007" causality="parameter" variability="fixed"
                    description="Limit of the commanded joint rate dq_des">
      <Real unit="rad/s" start="21.0" min="0.0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="kp_max" valueReference="1008" causality="parameter" variability="fixed"
                    description="Largest Kp sent to a motor">
      <Real unit="N.m/rad" start="200.0" min="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="kd_max" valueReference="1009" causality="parameter" variability="fixed"
                    description="Largest Kd sent to a motor">
      <Real unit="N.m.s/rad" start="20.0" min="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="joint_limit_margin" valueReference="1010" causality="parameter" variability="fixed"
                    description="A measured hip or knee this far outside its range stops the robot (damping)">
      <Real unit="rad" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="abduction_limit" valueReference="1011" causality="parameter" variability="fixed"
                    description="A measured |abduction| beyond this stops the robot (damping)">
      <Real unit="rad" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="e_stop" valueReference="1001" causality="parameter" variability="tunable"
                    description="Emergency stop: true sends damping only and fails every step">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="foot_force_scale" valueReference="1012" causality="parameter" variability="fixed"
                    description="Foot force sensor scale: N per count of LowState.footForce (calibrate on a real A1)">
      <Real unit="N" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="foot_force_offset" valueReference="1013" causality="parameter" variability="fixed"
                    description="Foot force sensor offset (counts)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="kf_position_noise" valueReference="1014" causality="parameter" variability="fixed"
                    description="Kalman filter: trunk position process noise (m per sqrt(s))">
      <Real start="0.002" min="0.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="kf_accel_noise" valueReference="1015" causality="parameter" variability="fixed"
                    description="Kalman filter: accelerometer noise on the velocity process (m/s2 per sqrt(Hz)); 0.05 trusts the accelerometer over the push-off foot's kinematic velocity">
      <Real start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="kf_foot_noise" valueReference="1016" causality="parameter" variability="fixed"
                    description="Kalman filter: stance foot process noise (m per sqrt(s))">
      <Real start="0.002" min="0.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="kf_kinematics_noise" valueReference="1017" causality="parameter" variability="fixed"
                    description="Kalman filter: leg-kinematics foot position noise">
      <Real unit="m" start="0.003" min="0.0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="kf_velocity_noise" valueReference="1018" causality="parameter" variability="fixed"
                    description="Kalman filter: leg-kinematics trunk velocity noise">
      <Real unit="m/s" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="kf_foot_height_noise" valueReference="1019" causality="parameter" variability="fixed"
                    description="Kalman filter: stance foot height on the mapped stone (0: height measurement off)">
      <Real unit="m" start="0.005" min="0.0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="kf_swing_inflation" valueReference="1020" causality="parameter" variability="fixed"
                    description="Kalman filter: noise inflation of a foot out of contact">
      <Real start="10000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="kf_velocity_gate" valueReference="1021" causality="parameter" variability="fixed"
                    description="Kalman filter: a stance foot velocity innovation beyond this many standard deviations is a slip and is not used (0: off)">
      <Real start="3.0" min="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="kf_settle" valueReference="1022" causality="parameter" variability="fixed"
                    description="Kalman filter: a foot velocity is used only after this long in contact (touchdown transients)">
      <Real unit="s" start="0.01" min="0.0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="contact_force_on" valueReference="1023" causality="parameter" variability="fixed"
                    description="Contact on above this normal force per foot pair (left + right sensors)">
      <Real unit="N" start="40.0" min="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="contact_force_off" valueReference="1024" causality="parameter" variability="fixed"
                    description="Contact off below this normal force per foot pair (hysteresis)">
      <Real unit="N" start="15.0" min="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="est_std_x" valueReference="1025" causality="local" variability="continuous"
                    description="Kalman filter standard deviation of base_x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="est_std_z" valueReference="1026" causality="local" variability="continuous"
                    description="Kalman filter standard deviation of base_z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="est_std_vx" valueReference="1027" causality="local" variability="continuous"
                    description="Kalman filter standard deviation of base_vx">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="est_std_vz" valueReference="1028" causality="local" variability="continuous"
                    description="Kalman filter standard deviation of base_vz">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="contact_confidence_front" valueReference="1029" causality="local" variability="continuous"
                    description="Front contact confidence in [0, 1]">
      <Real/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="contact_confidence_rear" valueReference="1030" causality="local" variability="continuous"
                    description="Rear contact confidence in [0, 1]">
      <Real/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="foot_force_sensor_front" valueReference="1031" causality="local" variability="continuous"
                    description="Front foot force sensors, left + right">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="foot_force_sensor_rear" valueReference="1032" causality="local" variability="continuous"
                    description="Rear foot force sensors, left + right">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="joint_asymmetry" valueReference="1033" causality="local" variability="continuous"
                    description="Largest left/right joint angle difference (the planar controller cannot see it)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="link_state_age" valueReference="1034" causality="local" variability="continuous"
                    description="Age of the newest valid state at the end of the step">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="link_tick" valueReference="1035" causality="local" variability="continuous"
                    description="Robot clock (LowState.tick) of the newest valid state: aligns the bridge log with the robot log">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="link_rtt" valueReference="1036" causality="local" variability="continuous"
                    description="Round trip of the newest command the robot echoed (a1-emulator only; 0 otherwise)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="link_sent" valueReference="1001" causality="local" variability="discrete"
                    description="Commands sent">
      <Integer/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="link_received" valueReference="1002" causality="local" variability="discrete"
                    description="Datagrams received">
      <Integer/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="link_accepted" valueReference="1003" causality="local" variability="discrete"
                    description="States accepted">
      <Integer/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="link_crc_errors" valueReference="1004" causality="local" variability="discrete"
                    description="States dropped for a bad CRC">
      <Integer/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="link_malformed" valueReference="1005" causality="local" variability="discrete"
                    description="Datagrams dropped for length, level flag or non-finite values">
      <Integer/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="link_duplicates" valueReference="1006" causality="local" variability="discrete"
                    description="States dropped as duplicates (same tick)">
      <Integer/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="link_out_of_order" valueReference="1007" causality="local" variability="discrete"
                    description="States dropped as out of order (older tick)">
      <Integer/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="link_steps_without_state" valueReference="1008" causality="local" variability="discrete"
                    description="Steps that received no new state">
      <Integer/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="link_limited_commands" valueReference="1009" causality="local" variability="discrete"
                    description="Steps whose command the limits changed">
      <Integer/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="watchdog_fired" valueReference="1002" causality="local" variability="discrete"
                    description="The link watchdog fired (latched)">
      <Boolean/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="stopped" valueReference="1003" causality="local" variability="discrete"
                    description="The robot is in damping mode (watchdog, limit or emergency stop; latched)">
      <Boolean/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="kf_accel_bias_noise" valueReference="1100" causality="parameter" variability="fixed"
                    description="Kalman filter: random walk of the accelerometer bias state (m/s2 per sqrt(s))">
      <Real start="0.01" min="0.0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="kf_accel_bias_prior" valueReference="1101" causality="parameter" variability="fixed"
                    description="Kalman filter: prior standard deviation of the accelerometer bias state (m/s2); 0 turns the bias state off">
      <Real start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="kf_slip_reset" valueReference="1102" causality="parameter" variability="fixed"
                    description="Sliding-foot detector: a stance foot faster than this over the ground (low-passed) is treated as out of contact until below half of it (m/s); 0 turns the detector off">
      <Real unit="m/s" start="0.08" min="0.0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="kf_slide_tau" valueReference="1103" causality="parameter" variability="fixed"
                    description="Sliding-foot detector: time constant of the low-pass of a foot's speed (s)">
      <Real unit="s" start="0.01" min="0.0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="kf_contact_stiffness" valueReference="1104" causality="parameter" variability="fixed"
                    description="Kalman filter: tangential stiffness of a stance foot pair's contact (N/m); the contact point stands -f_t/k_t from where it touched down, f_t the tangential ground force the joint torques balance; 0 turns the deflection off">
      <Real unit="N/m" start="30000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="kf_friction" valueReference="1105" causality="parameter" variability="fixed"
                    description="Kalman filter: friction coefficient of the ground; a stance foot whose torque-based ground force is outside the cone (|f_x| > mu f_z) is slipping and is not used for that step; 0 turns the check off">
      <Real start="0.8" min="0.0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="base_y" valueReference="1200" causality="local" variability="continuous"
                    description="Trunk-origin y in the world from the lateral Kalman filter: the y part of the Cheetah 3 filter on all four feet (3D leg kinematics with abduction, stance feet fixed) and the accelerometer; starts at 0 (the course's centre line). A local, not an output: A1Plant has no base_y and a replacement must offer exactly its interface">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="base_vy" valueReference="1201" causality="local" variability="continuous"
                    description="Trunk-origin velocity y (world) from the lateral Kalman filter">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="base_roll" valueReference="1202" causality="local" variability="continuous"
                    description="Trunk roll about +x from the IMU quaternion, ZYX Euler angle (as A1Plant3D's base_roll)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="base_yaw" valueReference="1203" causality="local" variability="continuous"
                    description="Trunk yaw about +z from the IMU quaternion, ZYX Euler angle (as A1Plant3D's base_yaw)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="base_roll_rate" valueReference="1204" causality="local" variability="continuous"
                    description="Time derivative of base_roll, from the gyroscope and the quaternion">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="base_yaw_rate" valueReference="1205" causality="local" variability="continuous"
                    description="Time derivative of base_yaw, from the gyroscope and the quaternion (0 at |pitch| = 90 deg)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="est_std_y" valueReference="1206" causality="local" variability="continuous"
                    description="Lateral Kalman filter standard deviation of base_y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="est_std_vy" valueReference="1207" causality="local" variability="continuous"
                    description="Lateral Kalman filter standard deviation of base_vy">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="kf_foot_rolling" valueReference="1106" causality="parameter" variability="fixed"
                    description="Kalman filter: fraction of a rolling sphere's motion a stance foot's centre makes (1: rolls by calf rate times foot radius, as on A1Plant's contact; 0: stays where it touched down, a contact that resists rolling)">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <!-- As A1Plant: every output is the newest state received in the last step; none
           depends directly on the inputs of the same step. -->
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <!-- The first state received during initialization and the map and start parameters. -->
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
