<?xml version="1.0" encoding="UTF-8"?>
<!-- A1Plant3D: the Unitree A1 of MuJoCo Menagerie in 3D on MuJoCo 3.17.0, on stepping stones; a drop-in
     for A1Plant (every A1Plant input and output, same name, type, unit and meaning as sagittal
     projections) plus 3D outputs and per-motor commands. The source of truth for the FMU's interface:
     fmu-plant/fmu-plant-3d/build.rs generates its Rust variable table from this file.
     Change the guid whenever the interface changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="A1Plant3D"
  guid="{6515d4f6-74d4-4418-9f21-698cbc26cd3b}"
  description="Unitree A1 (MuJoCo Menagerie unitree_a1/a1.xml, BSD-3-Clause, Unitree Robotics) in 3D on MuJoCo 3.17.0: 12 torque motors with a per-motor joint PD closed at every MuJoCo step, stepping stones as boxes, elliptic friction cones"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="A1Plant3D"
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
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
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
                    description="Stone 0: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 1: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 2: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 3: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 4: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 5: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 6: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 7: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 8: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 9: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 10: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 11: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 12: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 13: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 14: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 15: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 16: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 17: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 18: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 19: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 20: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 21: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 22: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 23: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 24: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 25: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 26: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 27: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 28: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 29: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 30: z of its top face (the stone is a box from floor_z up to it)">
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
                    description="Stone 31: z of its top face (the stone is a box from floor_z up to it)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="stone_width" valueReference="96" causality="parameter" variability="fixed"
                    description="Width of every stone along y, centred on y = 0">
      <Real unit="m" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="floor_z" valueReference="97" causality="parameter" variability="fixed"
                    description="Floor far below the stones: a missed stone means a fall; any body touching it sets fallen">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="payload_mass" valueReference="98" causality="parameter" variability="fixed"
                    description="Payload welded to the trunk (a point-like body, sphere inertia of radius 0.05 m), unknown to the controller (paper Case III); 0: none">
      <Real unit="kg" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="payload_x" valueReference="99" causality="parameter" variability="fixed"
                    description="Payload CoM x in the trunk frame">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="payload_z" valueReference="100" causality="parameter" variability="fixed"
                    description="Payload CoM z in the trunk frame">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="trunk_com_offset_x" valueReference="101" causality="parameter" variability="fixed"
                    description="Added to Menagerie's trunk CoM x (sweeps of CoM uncertainty)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="trunk_com_offset_y" valueReference="102" causality="parameter" variability="fixed"
                    description="Added to Menagerie's trunk CoM y (Menagerie's is already 4.1 mm off the mid-plane)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="friction_mu" valueReference="103" causality="parameter" variability="fixed"
                    description="Coulomb friction coefficient of the foot-stone contact: the stones (and the floor) have priority 2 over Menagerie's feet (priority 1), so MuJoCo takes this value, with the feet's torsional 0.02 and rolling 0.01, condim 6 and solimp (0.015 1 0.031) (the controller assumes 0.6)">
      <Real start="0.8" min="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="joint_damping" valueReference="104" causality="parameter" variability="fixed"
                    description="Viscous damping of every joint. Menagerie's 2 (1 on abduction) would cost 40 N.m at the 20 rad/s of a jump, more than the 33.5 N.m motor; 0.1 is a geared drive's viscous loss order (2 N.m at 20 rad/s)">
      <Real unit="N.m.s/rad" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="joint_armature" valueReference="105" causality="parameter" variability="fixed"
                    description="Reflected rotor inertia of every joint (Menagerie's 0.01)">
      <Real unit="kg.m2" start="0.01" min="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="joint_frictionloss" valueReference="106" causality="parameter" variability="fixed"
                    description="Coulomb friction torque of every joint, MuJoCo's frictionloss (Menagerie's 0.2)">
      <Real unit="N.m" start="0.2" min="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="init_q_front_hip" valueReference="107" causality="parameter" variability="fixed"
                    description="Initial front hip angle, both sides (A1/MuJoCo convention, about +y); abduction starts at 0">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="init_q_front_knee" valueReference="108" causality="parameter" variability="fixed"
                    description="Initial front knee angle, both sides (A1/MuJoCo convention, about +y); abduction starts at 0">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="init_q_rear_hip" valueReference="109" causality="parameter" variability="fixed"
                    description="Initial rear hip angle, both sides (A1/MuJoCo convention, about +y); abduction starts at 0">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="init_q_rear_knee" valueReference="110" causality="parameter" variability="fixed"
                    description="Initial rear knee angle, both sides (A1/MuJoCo convention, about +y); abduction starts at 0">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="init_pitch" valueReference="111" causality="parameter" variability="fixed"
                    description="Initial trunk pitch about +y (ZYX Euler angle)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="init_yaw" valueReference="112" causality="parameter" variability="fixed"
                    description="Initial trunk yaw about +z (ZYX Euler angle)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="init_on_first_stone" valueReference="0" causality="parameter" variability="fixed"
                    description="true: the feet start centred (in x) on stone 0, the lowest foot touching it; false: the trunk starts at init_x">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="init_x" valueReference="113" causality="parameter" variability="fixed"
                    description="Initial trunk-origin x when init_on_first_stone is false">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="init_y" valueReference="114" causality="parameter" variability="fixed"
                    description="Initial trunk-origin y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="init_foot_clearance" valueReference="115" causality="parameter" variability="fixed"
                    description="Initial gap between the lowest foot and the stone top">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="internal_step" valueReference="116" causality="parameter" variability="fixed"
                    description="MuJoCo's timestep; communication steps must be whole multiples of it. The motor PD is closed at every one">
      <Real unit="s" start="5e-4" min="1e-7"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="integrator" valueReference="0" causality="parameter" variability="fixed"
                    description="MuJoCo integrator: Euler, RK4, implicit or implicitfast">
      <String start="implicitfast"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="per_motor_command" valueReference="1" causality="parameter" variability="fixed"
                    description="false: the planar pair inputs (tau_front_hip, ...) drive both motors of a pair and the abduction motors are held at 0 by abduction_kp, abduction_kd (A1Bridge's mapping); true: the 60 per-motor inputs (tau_FR_abduction, ...) drive the 12 motors and the planar inputs are ignored">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="abduction_kp" valueReference="117" causality="parameter" variability="fixed"
                    description="Abduction hold stiffness when per_motor_command is false">
      <Real unit="N.m/rad" start="40.0" min="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="abduction_kd" valueReference="118" causality="parameter" variability="fixed"
                    description="Abduction hold damping when per_motor_command is false">
      <Real unit="N.m.s/rad" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="noise_seed" valueReference="1" causality="parameter" variability="fixed"
                    description="Seed of the sensor noise (the noise is a function of seed, MuJoCo step and channel: rolling back with fmi2SetFMUstate reproduces it)">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="joint_noise_std" valueReference="119" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian encoder noise on q_* (0: none)">
      <Real unit="rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="joint_rate_noise_std" valueReference="120" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian noise on dq_* (0: none)">
      <Real unit="rad/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="imu_gyro_noise_std" valueReference="121" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian gyroscope noise on imu_pitch_rate, imu_roll_rate, imu_yaw_rate (0: none)">
      <Real unit="rad/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="imu_acc_noise_std" valueReference="122" causality="parameter" variability="fixed"
                    description="Standard deviation of the white Gaussian accelerometer noise on imu_acc_x, imu_acc_y, imu_acc_z (0: none)">
      <Real unit="m/s2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="tau_front_hip" valueReference="123" causality="input" variability="continuous"
                    description="Torque command of each front hip motor (FR_thigh, FL_thigh), saturated at +-33.5 N.m with the PD; ignored when per_motor_command">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="tau_front_knee" valueReference="124" causality="input" variability="continuous"
                    description="Torque command of each front knee motor (FR_calf, FL_calf), saturated at +-33.5 N.m with the PD; ignored when per_motor_command">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="tau_rear_hip" valueReference="125" causality="input" variability="continuous"
                    description="Torque command of each rear hip motor (RR_thigh, RL_thigh), saturated at +-33.5 N.m with the PD; ignored when per_motor_command">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="tau_rear_knee" valueReference="126" causality="input" variability="continuous"
                    description="Torque command of each rear knee motor (RR_calf, RL_calf), saturated at +-33.5 N.m with the PD; ignored when per_motor_command">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="q_des_front_hip" valueReference="127" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every MuJoCo step, then saturates">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="q_des_front_knee" valueReference="128" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each front knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every MuJoCo step, then saturates">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="q_des_rear_hip" valueReference="129" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear hip motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every MuJoCo step, then saturates">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="q_des_rear_knee" valueReference="130" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of each rear knee motor: the motor closes tau = tau_cmd + kp (q_d - q) + kd (dq_d - dq) at every MuJoCo step, then saturates">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="dq_des_front_hip" valueReference="131" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="dq_des_front_knee" valueReference="132" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each front knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="dq_des_rear_hip" valueReference="133" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear hip motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="dq_des_rear_knee" valueReference="134" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of each rear knee motor">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="kp_front_hip" valueReference="135" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="kp_front_knee" valueReference="136" causality="input" variability="continuous"
                    description="Joint PD stiffness of each front knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="kp_rear_hip" valueReference="137" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear hip motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="kp_rear_knee" valueReference="138" causality="input" variability="continuous"
                    description="Joint PD stiffness of each rear knee motor (0: pure torque command)">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="kd_front_hip" valueReference="139" causality="input" variability="continuous"
                    description="Joint PD damping of each front hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="kd_front_knee" valueReference="140" causality="input" variability="continuous"
                    description="Joint PD damping of each front knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="kd_rear_hip" valueReference="141" causality="input" variability="continuous"
                    description="Joint PD damping of each rear hip motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="kd_rear_knee" valueReference="142" causality="input" variability="continuous"
                    description="Joint PD damping of each rear knee motor (0: pure torque command)">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="tau_FR_abduction" valueReference="143" causality="input" variability="continuous"
                    description="Torque command of motor FR_abduction when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="q_des_FR_abduction" valueReference="144" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FR_abduction when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="dq_des_FR_abduction" valueReference="145" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FR_abduction when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="kp_FR_abduction" valueReference="146" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FR_abduction when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="kd_FR_abduction" valueReference="147" causality="input" variability="continuous"
                    description="Joint PD damping of motor FR_abduction when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="tau_FR_thigh" valueReference="148" causality="input" variability="continuous"
                    description="Torque command of motor FR_thigh when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="q_des_FR_thigh" valueReference="149" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FR_thigh when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="dq_des_FR_thigh" valueReference="150" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FR_thigh when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="kp_FR_thigh" valueReference="151" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FR_thigh when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="kd_FR_thigh" valueReference="152" causality="input" variability="continuous"
                    description="Joint PD damping of motor FR_thigh when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="tau_FR_calf" valueReference="153" causality="input" variability="continuous"
                    description="Torque command of motor FR_calf when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="q_des_FR_calf" valueReference="154" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FR_calf when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="dq_des_FR_calf" valueReference="155" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FR_calf when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="kp_FR_calf" valueReference="156" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FR_calf when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="kd_FR_calf" valueReference="157" causality="input" variability="continuous"
                    description="Joint PD damping of motor FR_calf when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="tau_FL_abduction" valueReference="158" causality="input" variability="continuous"
                    description="Torque command of motor FL_abduction when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="q_des_FL_abduction" valueReference="159" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FL_abduction when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="dq_des_FL_abduction" valueReference="160" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FL_abduction when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="kp_FL_abduction" valueReference="161" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FL_abduction when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="kd_FL_abduction" valueReference="162" causality="input" variability="continuous"
                    description="Joint PD damping of motor FL_abduction when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="tau_FL_thigh" valueReference="163" causality="input" variability="continuous"
                    description="Torque command of motor FL_thigh when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="q_des_FL_thigh" valueReference="164" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FL_thigh when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="dq_des_FL_thigh" valueReference="165" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FL_thigh when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="kp_FL_thigh" valueReference="166" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FL_thigh when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="kd_FL_thigh" valueReference="167" causality="input" variability="continuous"
                    description="Joint PD damping of motor FL_thigh when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="tau_FL_calf" valueReference="168" causality="input" variability="continuous"
                    description="Torque command of motor FL_calf when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="q_des_FL_calf" valueReference="169" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor FL_calf when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="dq_des_FL_calf" valueReference="170" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor FL_calf when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="kp_FL_calf" valueReference="171" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor FL_calf when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="kd_FL_calf" valueReference="172" causality="input" variability="continuous"
                    description="Joint PD damping of motor FL_calf when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="tau_RR_abduction" valueReference="173" causality="input" variability="continuous"
                    description="Torque command of motor RR_abduction when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="q_des_RR_abduction" valueReference="174" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RR_abduction when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="dq_des_RR_abduction" valueReference="175" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RR_abduction when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="kp_RR_abduction" valueReference="176" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RR_abduction when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="kd_RR_abduction" valueReference="177" causality="input" variability="continuous"
                    description="Joint PD damping of motor RR_abduction when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="tau_RR_thigh" valueReference="178" causality="input" variability="continuous"
                    description="Torque command of motor RR_thigh when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="q_des_RR_thigh" valueReference="179" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RR_thigh when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="dq_des_RR_thigh" valueReference="180" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RR_thigh when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="kp_RR_thigh" valueReference="181" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RR_thigh when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="kd_RR_thigh" valueReference="182" causality="input" variability="continuous"
                    description="Joint PD damping of motor RR_thigh when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="tau_RR_calf" valueReference="183" causality="input" variability="continuous"
                    description="Torque command of motor RR_calf when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="q_des_RR_calf" valueReference="184" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RR_calf when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="dq_des_RR_calf" valueReference="185" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RR_calf when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="kp_RR_calf" valueReference="186" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RR_calf when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="kd_RR_calf" valueReference="187" causality="input" variability="continuous"
                    description="Joint PD damping of motor RR_calf when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="tau_RL_abduction" valueReference="188" causality="input" variability="continuous"
                    description="Torque command of motor RL_abduction when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="q_des_RL_abduction" valueReference="189" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RL_abduction when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="dq_des_RL_abduction" valueReference="190" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RL_abduction when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="kp_RL_abduction" valueReference="191" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RL_abduction when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="kd_RL_abduction" valueReference="192" causality="input" variability="continuous"
                    description="Joint PD damping of motor RL_abduction when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="tau_RL_thigh" valueReference="193" causality="input" variability="continuous"
                    description="Torque command of motor RL_thigh when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="q_des_RL_thigh" valueReference="194" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RL_thigh when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="dq_des_RL_thigh" valueReference="195" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RL_thigh when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="kp_RL_thigh" valueReference="196" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RL_thigh when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="kd_RL_thigh" valueReference="197" causality="input" variability="continuous"
                    description="Joint PD damping of motor RL_thigh when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="tau_RL_calf" valueReference="198" causality="input" variability="continuous"
                    description="Torque command of motor RL_calf when per_motor_command, saturated at +-33.5 N.m with the PD">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="q_des_RL_calf" valueReference="199" causality="input" variability="continuous"
                    description="Joint PD setpoint q_d of motor RL_calf when per_motor_command">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="dq_des_RL_calf" valueReference="200" causality="input" variability="continuous"
                    description="Joint PD setpoint dq_d of motor RL_calf when per_motor_command">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="kp_RL_calf" valueReference="201" causality="input" variability="continuous"
                    description="Joint PD stiffness of motor RL_calf when per_motor_command">
      <Real unit="N.m/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="kd_RL_calf" valueReference="202" causality="input" variability="continuous"
                    description="Joint PD damping of motor RL_calf when per_motor_command">
      <Real unit="N.m.s/rad" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="base_x" valueReference="203" causality="output" variability="continuous"
                    description="Trunk-origin x in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="base_z" valueReference="204" causality="output" variability="continuous"
                    description="Trunk-origin z in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="base_pitch" valueReference="205" causality="output" variability="continuous"
                    description="Trunk pitch about +y, ZYX Euler angle from the trunk quaternion (positive: nose down)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="base_vx" valueReference="206" causality="output" variability="continuous"
                    description="Trunk-origin velocity x (world)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="base_vz" valueReference="207" causality="output" variability="continuous"
                    description="Trunk-origin velocity z (world)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="base_pitch_rate" valueReference="208" causality="output" variability="continuous"
                    description="Time derivative of base_pitch">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="q_front_hip" valueReference="209" causality="output" variability="continuous"
                    description="front hip joint angle: mean of FR_thigh, FL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="q_front_knee" valueReference="210" causality="output" variability="continuous"
                    description="front knee joint angle: mean of FR_calf, FL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="q_rear_hip" valueReference="211" causality="output" variability="continuous"
                    description="rear hip joint angle: mean of RR_thigh, RL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="q_rear_knee" valueReference="212" causality="output" variability="continuous"
                    description="rear knee joint angle: mean of RR_calf, RL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="dq_front_hip" valueReference="213" causality="output" variability="continuous"
                    description="front hip joint rate: mean of FR_thigh, FL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="dq_front_knee" valueReference="214" causality="output" variability="continuous"
                    description="front knee joint rate: mean of FR_calf, FL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="dq_rear_hip" valueReference="215" causality="output" variability="continuous"
                    description="rear hip joint rate: mean of RR_thigh, RL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="dq_rear_knee" valueReference="216" causality="output" variability="continuous"
                    description="rear knee joint rate: mean of RR_calf, RL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="foot_front_x" valueReference="217" causality="output" variability="continuous"
                    description="front feet: mean of the FR, FL foot centres, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="foot_front_z" valueReference="218" causality="output" variability="continuous"
                    description="front feet: mean of the FR, FL foot centres, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="foot_rear_x" valueReference="219" causality="output" variability="continuous"
                    description="rear feet: mean of the RR, RL foot centres, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="foot_rear_z" valueReference="220" causality="output" variability="continuous"
                    description="rear feet: mean of the RR, RL foot centres, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="foot_front_vx" valueReference="221" causality="output" variability="continuous"
                    description="front feet: mean of the FR, FL foot centre velocities, world x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="foot_front_vz" valueReference="222" causality="output" variability="continuous"
                    description="front feet: mean of the FR, FL foot centre velocities, world z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="foot_rear_vx" valueReference="223" causality="output" variability="continuous"
                    description="rear feet: mean of the RR, RL foot centre velocities, world x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="foot_rear_vz" valueReference="224" causality="output" variability="continuous"
                    description="rear feet: mean of the RR, RL foot centre velocities, world z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="contact_front" valueReference="2" causality="output" variability="discrete"
                    description="Either front foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="contact_rear" valueReference="3" causality="output" variability="discrete"
                    description="Either rear foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="force_front_x" valueReference="225" causality="output" variability="continuous"
                    description="Terrain force on the front feet (both together), world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="force_front_z" valueReference="226" causality="output" variability="continuous"
                    description="Terrain force on the front feet (both together), world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="force_rear_x" valueReference="227" causality="output" variability="continuous"
                    description="Terrain force on the rear feet (both together), world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="force_rear_z" valueReference="228" causality="output" variability="continuous"
                    description="Terrain force on the rear feet (both together), world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="stone_front" valueReference="2" causality="output" variability="discrete"
                    description="Index of the stone under the front foot carrying more normal force, -1 if neither touches a stone">
      <Integer/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="stone_rear" valueReference="3" causality="output" variability="discrete"
                    description="Index of the stone under the rear foot carrying more normal force, -1 if neither touches a stone">
      <Integer/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="imu_pitch" valueReference="229" causality="output" variability="continuous"
                    description="IMU pitch (base_pitch)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="imu_pitch_rate" valueReference="230" causality="output" variability="continuous"
                    description="IMU gyro about the trunk's +y axis (body-frame angular velocity)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="imu_acc_x" valueReference="231" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame x (specific force, mean over the last 1 ms as an oversampling IMU reports it)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="imu_acc_z" valueReference="232" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame z (specific force, mean over the last 1 ms; +9.81 at rest)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="com_x" valueReference="233" causality="output" variability="continuous"
                    description="Whole-body CoM x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="com_z" valueReference="234" causality="output" variability="continuous"
                    description="Whole-body CoM z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="com_vx" valueReference="235" causality="output" variability="continuous"
                    description="Whole-body CoM velocity x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="com_vz" valueReference="236" causality="output" variability="continuous"
                    description="Whole-body CoM velocity z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="tau_applied_front_hip" valueReference="237" causality="output" variability="continuous"
                    description="Torque the front hip motors produced after saturation: mean of FR_thigh, FL_thigh (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="tau_applied_front_knee" valueReference="238" causality="output" variability="continuous"
                    description="Torque the front knee motors produced after saturation: mean of FR_calf, FL_calf (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="tau_applied_rear_hip" valueReference="239" causality="output" variability="continuous"
                    description="Torque the rear hip motors produced after saturation: mean of RR_thigh, RL_thigh (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="tau_applied_rear_knee" valueReference="240" causality="output" variability="continuous"
                    description="Torque the rear knee motors produced after saturation: mean of RR_calf, RL_calf (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="collision" valueReference="4" causality="output" variability="discrete"
                    description="A robot geom other than a foot (trunk, hips, thighs, shins) touched a stone or the floor during the last communication step (a shin capsule touching inside its foot sphere, as Menagerie's soft feet sink, counts as the foot)">
      <Boolean/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="fallen" valueReference="5" causality="output" variability="discrete"
                    description="Latched: a robot geom touched the floor, the trunk origin went below the lowest stone top, or the trunk turned over (|pitch| or |roll| past 90 degrees)">
      <Boolean/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="max_penetration" valueReference="241" causality="output" variability="continuous"
                    description="Deepest contact penetration during the last communication step">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="base_y" valueReference="242" causality="output" variability="continuous"
                    description="Trunk-origin y in the world">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="base_vy" valueReference="243" causality="output" variability="continuous"
                    description="Trunk-origin velocity y (world)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="base_roll" valueReference="244" causality="output" variability="continuous"
                    description="Trunk roll about +x, ZYX Euler angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="base_yaw" valueReference="245" causality="output" variability="continuous"
                    description="Trunk yaw about +z, ZYX Euler angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="base_roll_rate" valueReference="246" causality="output" variability="continuous"
                    description="Time derivative of base_roll">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="base_yaw_rate" valueReference="247" causality="output" variability="continuous"
                    description="Time derivative of base_yaw">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="base_qw" valueReference="248" causality="output" variability="continuous"
                    description="Trunk orientation quaternion (w, x, y, z), component w">
      <Real/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="base_qx" valueReference="249" causality="output" variability="continuous"
                    description="Trunk orientation quaternion (w, x, y, z), component x">
      <Real/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="base_qy" valueReference="250" causality="output" variability="continuous"
                    description="Trunk orientation quaternion (w, x, y, z), component y">
      <Real/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="base_qz" valueReference="251" causality="output" variability="continuous"
                    description="Trunk orientation quaternion (w, x, y, z), component z">
      <Real/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="imu_roll_rate" valueReference="252" causality="output" variability="continuous"
                    description="IMU gyro about the trunk's +x axis (body-frame angular velocity)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="imu_yaw_rate" valueReference="253" causality="output" variability="continuous"
                    description="IMU gyro about the trunk's +z axis (body-frame angular velocity)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="imu_acc_y" valueReference="254" causality="output" variability="continuous"
                    description="Accelerometer, trunk frame y (specific force, mean over the last 1 ms)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="com_y" valueReference="255" causality="output" variability="continuous"
                    description="Whole-body CoM y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="com_vy" valueReference="256" causality="output" variability="continuous"
                    description="Whole-body CoM velocity y">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="q_FR_abduction" valueReference="257" causality="output" variability="continuous"
                    description="Joint angle of motor FR_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="q_FR_thigh" valueReference="258" causality="output" variability="continuous"
                    description="Joint angle of motor FR_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="q_FR_calf" valueReference="259" causality="output" variability="continuous"
                    description="Joint angle of motor FR_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="q_FL_abduction" valueReference="260" causality="output" variability="continuous"
                    description="Joint angle of motor FL_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="q_FL_thigh" valueReference="261" causality="output" variability="continuous"
                    description="Joint angle of motor FL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="q_FL_calf" valueReference="262" causality="output" variability="continuous"
                    description="Joint angle of motor FL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="q_RR_abduction" valueReference="263" causality="output" variability="continuous"
                    description="Joint angle of motor RR_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="q_RR_thigh" valueReference="264" causality="output" variability="continuous"
                    description="Joint angle of motor RR_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="q_RR_calf" valueReference="265" causality="output" variability="continuous"
                    description="Joint angle of motor RR_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="q_RL_abduction" valueReference="266" causality="output" variability="continuous"
                    description="Joint angle of motor RL_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="q_RL_thigh" valueReference="267" causality="output" variability="continuous"
                    description="Joint angle of motor RL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="q_RL_calf" valueReference="268" causality="output" variability="continuous"
                    description="Joint angle of motor RL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="dq_FR_abduction" valueReference="269" causality="output" variability="continuous"
                    description="Joint rate of motor FR_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="dq_FR_thigh" valueReference="270" causality="output" variability="continuous"
                    description="Joint rate of motor FR_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="dq_FR_calf" valueReference="271" causality="output" variability="continuous"
                    description="Joint rate of motor FR_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="dq_FL_abduction" valueReference="272" causality="output" variability="continuous"
                    description="Joint rate of motor FL_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="dq_FL_thigh" valueReference="273" causality="output" variability="continuous"
                    description="Joint rate of motor FL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="dq_FL_calf" valueReference="274" causality="output" variability="continuous"
                    description="Joint rate of motor FL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="dq_RR_abduction" valueReference="275" causality="output" variability="continuous"
                    description="Joint rate of motor RR_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="dq_RR_thigh" valueReference="276" causality="output" variability="continuous"
                    description="Joint rate of motor RR_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="dq_RR_calf" valueReference="277" causality="output" variability="continuous"
                    description="Joint rate of motor RR_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="dq_RL_abduction" valueReference="278" causality="output" variability="continuous"
                    description="Joint rate of motor RL_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="dq_RL_thigh" valueReference="279" causality="output" variability="continuous"
                    description="Joint rate of motor RL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="dq_RL_calf" valueReference="280" causality="output" variability="continuous"
                    description="Joint rate of motor RL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="tau_applied_FR_abduction" valueReference="281" causality="output" variability="continuous"
                    description="Torque motor FR_abduction produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="tau_applied_FR_thigh" valueReference="282" causality="output" variability="continuous"
                    description="Torque motor FR_thigh produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="tau_applied_FR_calf" valueReference="283" causality="output" variability="continuous"
                    description="Torque motor FR_calf produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="tau_applied_FL_abduction" valueReference="284" causality="output" variability="continuous"
                    description="Torque motor FL_abduction produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="tau_applied_FL_thigh" valueReference="285" causality="output" variability="continuous"
                    description="Torque motor FL_thigh produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="tau_applied_FL_calf" valueReference="286" causality="output" variability="continuous"
                    description="Torque motor FL_calf produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="tau_applied_RR_abduction" valueReference="287" causality="output" variability="continuous"
                    description="Torque motor RR_abduction produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="tau_applied_RR_thigh" valueReference="288" causality="output" variability="continuous"
                    description="Torque motor RR_thigh produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="tau_applied_RR_calf" valueReference="289" causality="output" variability="continuous"
                    description="Torque motor RR_calf produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="tau_applied_RL_abduction" valueReference="290" causality="output" variability="continuous"
                    description="Torque motor RL_abduction produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="tau_applied_RL_thigh" valueReference="291" causality="output" variability="continuous"
                    description="Torque motor RL_thigh produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="tau_applied_RL_calf" valueReference="292" causality="output" variability="continuous"
                    description="Torque motor RL_calf produced after saturation (last MuJoCo step)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="foot_FR_x" valueReference="293" causality="output" variability="continuous"
                    description="FR foot sphere centre, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="foot_FR_y" valueReference="294" causality="output" variability="continuous"
                    description="FR foot sphere centre, world y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="foot_FR_z" valueReference="295" causality="output" variability="continuous"
                    description="FR foot sphere centre, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="foot_FL_x" valueReference="296" causality="output" variability="continuous"
                    description="FL foot sphere centre, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="foot_FL_y" valueReference="297" causality="output" variability="continuous"
                    description="FL foot sphere centre, world y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="foot_FL_z" valueReference="298" causality="output" variability="continuous"
                    description="FL foot sphere centre, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="foot_RR_x" valueReference="299" causality="output" variability="continuous"
                    description="RR foot sphere centre, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="foot_RR_y" valueReference="300" causality="output" variability="continuous"
                    description="RR foot sphere centre, world y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="foot_RR_z" valueReference="301" causality="output" variability="continuous"
                    description="RR foot sphere centre, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="foot_RL_x" valueReference="302" causality="output" variability="continuous"
                    description="RL foot sphere centre, world x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="foot_RL_y" valueReference="303" causality="output" variability="continuous"
                    description="RL foot sphere centre, world y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="foot_RL_z" valueReference="304" causality="output" variability="continuous"
                    description="RL foot sphere centre, world z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="contact_FR" valueReference="6" causality="output" variability="discrete"
                    description="FR foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="contact_FL" valueReference="7" causality="output" variability="discrete"
                    description="FL foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="contact_RR" valueReference="8" causality="output" variability="discrete"
                    description="RR foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="contact_RL" valueReference="9" causality="output" variability="discrete"
                    description="RL foot touches the terrain (last MuJoCo step)">
      <Boolean/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="force_FR_x" valueReference="305" causality="output" variability="continuous"
                    description="Force of the terrain on the FR foot, world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="force_FR_y" valueReference="306" causality="output" variability="continuous"
                    description="Force of the terrain on the FR foot, world y (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="force_FR_z" valueReference="307" causality="output" variability="continuous"
                    description="Force of the terrain on the FR foot, world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="force_FL_x" valueReference="308" causality="output" variability="continuous"
                    description="Force of the terrain on the FL foot, world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="force_FL_y" valueReference="309" causality="output" variability="continuous"
                    description="Force of the terrain on the FL foot, world y (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="force_FL_z" valueReference="310" causality="output" variability="continuous"
                    description="Force of the terrain on the FL foot, world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="force_RR_x" valueReference="311" causality="output" variability="continuous"
                    description="Force of the terrain on the RR foot, world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="force_RR_y" valueReference="312" causality="output" variability="continuous"
                    description="Force of the terrain on the RR foot, world y (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="force_RR_z" valueReference="313" causality="output" variability="continuous"
                    description="Force of the terrain on the RR foot, world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="force_RL_x" valueReference="314" causality="output" variability="continuous"
                    description="Force of the terrain on the RL foot, world x (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="force_RL_y" valueReference="315" causality="output" variability="continuous"
                    description="Force of the terrain on the RL foot, world y (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="force_RL_z" valueReference="316" causality="output" variability="continuous"
                    description="Force of the terrain on the RL foot, world z (last MuJoCo step)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="stone_FR" valueReference="4" causality="output" variability="discrete"
                    description="Index of the stone the FR foot touches, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="stone_FL" valueReference="5" causality="output" variability="discrete"
                    description="Index of the stone the FL foot touches, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="stone_RR" valueReference="6" causality="output" variability="discrete"
                    description="Index of the stone the RR foot touches, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="stone_RL" valueReference="7" causality="output" variability="discrete"
                    description="Index of the stone the RL foot touches, -1 if none">
      <Integer/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="sagittal_lock" valueReference="10" causality="parameter" variability="fixed"
                    description="Diagnosis: true welds the trunk to a carrier that only slides in x and z and turns about y (a planarizing boom), locking the lateral, roll and yaw freedoms; the legs and abduction joints stay free. Needs init_yaw = 0">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="287" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
