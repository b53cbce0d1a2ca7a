<?xml version="1.0" encoding="UTF-8"?>
<!-- A1Plant: the Unitree A1 in the sagittal plane on stepping stones. The source of truth for the
     FMU's interface: fmu-plant/build.rs generates its Rust variable table from this file.
     Change the guid whenever the interface changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="A1Plant"
  guid="{2e1d8451-d15a-4b97-a493-c95c6424a021}"
  description="Unitree A1, sagittal 5-link model (paper eq. (1)): floating base + 4 joint pairs, exact rigid-body dynamics, Hunt-Crossley contact with Coulomb stick-slip friction on stepping stones"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="A1Plant"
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
                    description="Number of stepping stones in use (1..32); stones 0..stone_count-1 are read">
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
    <ScalarVariable name="floor_z" valueReference="96" causality="parameter" variability="fixed"
                    description="Floor far below the stones: a missed stone means a fall">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="payload_mass" valueReference="97" causality="parameter" variability="fixed"
                    description="Payload on the trunk, unknown to the controller (paper Case III)">
      <Real unit="kg" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="payload_x" valueReference="98" causality="parameter" variability="fixed"
                    description="Payload CoM x in the trunk frame">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="payload_z" valueReference="99" causality="parameter" variability="fixed"
                    description="Payload CoM z in the trunk frame">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="friction_mu" valueReference="100" causality="parameter" variability="fixed"
                    description="Coulomb friction coefficient of the ground (the controller assumes 0.6)">
      <Real start="0.8" min="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="contact_stiffness" valueReference="101" causality="parameter" variability="fixed"
                    description="Hunt-Crossley stiffness k in f = k d^n (1 + c dd/dt)">
      <Real unit="N/m1.5" start="3e7" min="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="contact_exponent" valueReference="102" causality="parameter" variability="fixed"
                    description="Hunt-Crossley penetration exponent n">
      <Real start="1.5" min="1.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="contact_dissipation" valueReference="103" causality="parameter" variability="fixed"
                    description="Hunt-Crossley dissipation c">
      <Real unit="s/m" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="contact_tangential_stiffness" valueReference="104" causality="parameter" variability="fixed"
                    description="Stick anchor spring of Coulomb friction">
      <Real unit="N/m" start="3e4" min="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="contact_tangential_damping" valueReference="105" causality="parameter" variability="fixed"
                    description="Stick anchor damping of Coulomb friction">
      <Real unit="N.s/m" start="60.0" min="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="joint_damping" valueReference="106" causality="parameter" variability="fixed"
                    description="Viscous damping per motor">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="joint_armature" valueReference="107" causality="parameter" variability="fixed"
                    description="Reflected rotor inertia per motor">
      <Real unit="kg.m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="joint_friction" valueReference="108" causality="parameter" variability="fixed"
                    description="Coulomb joint friction torque per motor">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="init_q_front_hip" valueReference="109" causality="parameter" variability="fixed"
                    description="Initial front hip angle (A1/MuJoCo convention, about +y)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="init_q_front_knee" valueReference="110" causality="parameter" variability="fixed"
                    description="Initial front knee angle (A1/MuJoCo convention, about +y)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="init_q_rear_hip" valueReference="111" causality="parameter" variability="fixed"
                    description="Initial rear hip angle (A1/MuJoCo convention, about +y)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="init_q_rear_knee" valueReference="112" causality="parameter" variability="fixed"
                    description="Initial rear knee angle (A1/MuJoCo convention, about +y)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="init_pitch" valueReference="113" causality="parameter" variability="fixed"
                    description="Initial trunk pitch about +y">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="init_on_first_stone" valueReference="0" causality="parameter" variability="fixed"
                    description="true: the feet start centred on stone 0, touching it; false: the trunk starts at init_x">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="init_x" valueReference="114" causality="parameter" variability="fixed"
                    description="Initial trunk-origin x when init_on_first_stone is false">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="init_foot_clearance" valueReference="115" causality="parameter" variability="fixed"
                    description="Initial gap between the lower foot and the stone top">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="internal_step" valueReference="116" causality="parameter" variability="fixed"
                    description="Fixed internal integration step; communication steps must be whole multiples of it">
      <Real unit="s" start="1e-4" min="1e-7"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="tau_front_hip" valueReference="117" causality="input" variability="continuous"
                    description="Torque command of each front hip motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="tau_front_knee" valueReference="118" causality="input" variability="continuous"
                    description="Torque command of each front knee motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="tau_rear_hip" valueReference="119" causality="input" variability="continuous"
                    description="Torque command of each rear hip motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="tau_rear_knee" valueReference="120" causality="input" variability="continuous"
                    description="Torque command of each rear knee motor (left and right alike), saturated at +-33.5 N.m">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="base_x" valueReference="121" causality="output" variability="continuous"
                    description="Trunk-origin x in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="base_z" valueReference="122" causality="output" variability="continuous"
                    description="Trunk-origin z in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="base_pitch" valueReference="123" causality="output" variability="continuous"
                    description="Trunk pitch about +y (positive: nose down)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="base_vx" valueReference="124" causality="output" variability="continuous"
                    description="Trunk-origin velocity x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="base_vz" valueReference="125" causality="output" variability="continuous"
                    description="Trunk-origin velocity z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="base_pitch_rate" valueReference="126" causality="output" variability="continuous"
                    description="Trunk pitch rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="q_front_hip" valueReference="127" causality="output" variability="continuous"
                    description="front hip joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="q_front_knee" valueReference="128" causality="output" variability="continuous"
                    description="front knee joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="q_rear_hip" valueReference="129" causality="output" variability="continuous"
                    description="rear hip joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="q_rear_knee" valueReference="130" causality="output" variability="continuous"
                    description="rear knee joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="dq_front_hip" valueReference="131" causality="output" variability="continuous"
                    description="front hip joint rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="dq_front_knee" valueReference="132" causality="output" variability="continuous"
                    description="front knee joint rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="dq_rear_hip" valueReference="133" causality="output" variability="continuous"
                    description="rear hip joint rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="dq_rear_knee" valueReference="134" causality="output" variability="continuous"
                    description="rear knee joint rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="foot_front_x" valueReference="135" causality="output" variability="continuous"
                    description="front foot centre x in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="foot_front_z" valueReference="136" causality="output" variability="continuous"
                    description="front foot centre z in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="foot_rear_x" valueReference="137" causality="output" variability="continuous"
                    description="rear foot centre x in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="foot_rear_z" valueReference="138" causality="output" variability="continuous"
                    description="rear foot centre z in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="foot_front_vx" valueReference="139" causality="output" variability="continuous"
                    description="front foot centre velocity x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="foot_front_vz" valueReference="140" causality="output" variability="continuous"
                    description="front foot centre velocity z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="foot_rear_vx" valueReference="141" causality="output" variability="continuous"
                    description="rear foot centre velocity x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="foot_rear_vz" valueReference="142" causality="output" variability="continuous"
                    description="rear foot centre velocity z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="contact_front" valueReference="1" causality="output" variability="discrete"
                    description="front foot touches the terrain (last internal step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="contact_rear" valueReference="2" causality="output" variability="discrete"
                    description="rear foot touches the terrain (last internal step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="force_front_x" valueReference="143" causality="output" variability="continuous"
                    description="Terrain force on the front feet (both together), world x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="force_front_z" valueReference="144" causality="output" variability="continuous"
                    description="Terrain force on the front feet (both together), world z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="force_rear_x" valueReference="145" causality="output" variability="continuous"
                    description="Terrain force on the rear feet (both together), world x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="force_rear_z" valueReference="146" causality="output" variability="continuous"
                    description="Terrain force on the rear feet (both together), world z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="stone_front" valueReference="1" causality="output" variability="discrete"
                    description="Index of the stone the front foot stands on, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="stone_rear" valueReference="2" causality="output" variability="discrete"
                    description="Index of the stone the rear foot stands on, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="imu_pitch" valueReference="147" causality="output" variability="continuous"
                    description="IMU pitch">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="imu_pitch_rate" valueReference="148" causality="output" variability="continuous"
                    description="IMU gyro about +y">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="imu_acc_x" valueReference="149" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame x (specific force, mean over the last 1 ms as an oversampling IMU reports it)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="imu_acc_z" valueReference="150" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame z (specific force, mean over the last 1 ms; +9.81 at rest)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="com_x" valueReference="151" causality="output" variability="continuous"
                    description="Whole-body CoM x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="com_z" valueReference="152" causality="output" variability="continuous"
                    description="Whole-body CoM z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="com_vx" valueReference="153" causality="output" variability="continuous"
                    description="Whole-body CoM velocity x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="com_vz" valueReference="154" causality="output" variability="continuous"
                    description="Whole-body CoM velocity z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="tau_applied_front_hip" valueReference="155" causality="output" variability="continuous"
                    description="Torque each front hip motor produced after saturation (last internal step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="tau_applied_front_knee" valueReference="156" causality="output" variability="continuous"
                    description="Torque each front knee motor produced after saturation (last internal step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="tau_applied_rear_hip" valueReference="157" causality="output" variability="continuous"
                    description="Torque each rear hip motor produced after saturation (last internal step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="tau_applied_rear_knee" valueReference="158" causality="output" variability="continuous"
                    description="Torque each rear knee motor produced after saturation (last internal step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="collision" valueReference="3" causality="output" variability="discrete"
                    description="A knee, hip or the trunk touched the terrain during the last communication step">
      <Boolean/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="fallen" valueReference="4" causality="output" variability="discrete"
                    description="Latched: a body touched the floor, the trunk went below the lowest stone top, or |pitch| &gt; 90 deg">
      <Boolean/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="max_penetration" valueReference="159" causality="output" variability="continuous"
                    description="Deepest contact penetration during the last communication step">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="q_des_front_hip" valueReference="160" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="q_des_front_knee" valueReference="161" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="q_des_rear_hip" valueReference="162" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="q_des_rear_knee" valueReference="163" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every internal step, as the A1's motor boards do">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="dq_des_front_hip" valueReference="164" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="dq_des_front_knee" valueReference="165" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="dq_des_rear_hip" valueReference="166" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="dq_des_rear_knee" valueReference="167" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="kp_front_hip" valueReference="168" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="kp_front_knee" valueReference="169" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="kp_rear_hip" valueReference="170" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="kp_rear_knee" valueReference="171" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="kd_front_hip" valueReference="172" causality="input" variability="continuous"
                    description="Joint PD damping of each front hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="kd_front_knee" valueReference="173" causality="input" variability="continuous"
                    description="Joint PD damping of each front knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="kd_rear_hip" valueReference="174" causality="input" variability="continuous"
                    description="Joint PD damping of each rear hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="kd_rear_knee" valueReference="175" causality="input" variability="continuous"
                    description="Joint PD damping of each rear knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="noise_seed" valueReference="176" causality="parameter" variability="fixed"
                    description="Seed of the sensor noise (the noise is a function of seed, internal step and channel: rollback reproduces it)">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="joint_noise_std" valueReference="177" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian encoder noise on q_* (0: none)">
      <Real unit="rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="joint_rate_noise_std" valueReference="178" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian noise on dq_* (0: none)">
      <Real unit="rad/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="imu_gyro_noise_std" valueReference="179" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian gyroscope noise on imu_pitch_rate (0: none)">
      <Real unit="rad/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="imu_acc_noise_std" valueReference="180" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian accelerometer noise on imu_acc_x and imu_acc_z (0: none)">
      <Real unit="m/s2" start="0.0" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <!-- Every output is a function of the state reached by the last step: none depends
           directly on the torque inputs, so a master can read them before setting inputs. -->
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
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <!-- At initialization the outputs follow from the parameters (stones, initial pose, ...),
           never from the torque inputs. -->
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
