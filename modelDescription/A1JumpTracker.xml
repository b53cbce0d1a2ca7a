<?xml version="1.0" encoding="UTF-8"?>
<!-- A1JumpTracker: the 1 kHz tracking controller of the jumping controller (paper Section IV and
     Fig. 2): gait scheduler, reference playback, (10)-(12) and the Cartesian swing PD. The source of
     truth for the FMU's interface: fmu-controller/fmu-tracker/build.rs generates its Rust variable
     table from this file. Change the guid whenever the interface changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="A1JumpTracker"
  guid="{26ec2767-adf7-4e38-8fad-095e9624a246}"
  description="Tracking controller of the A1 jumping controller: jump state machine and gait scheduler over the gait library (start, periodic, stop; D_step from the stone map), reference playback, feed-forward (10)-(11) with the joint PD (12), Cartesian swing PD, motor saturation; carries the gait library in resources/"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="A1JumpTracker"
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
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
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
    <ScalarVariable name="period" valueReference="0" causality="parameter" variability="fixed"
                    description="Sample period of the tracking law; it runs at k*period on its own clock whatever the communication step (the paper: 1 kHz)">
      <Real unit="s" start="0.001" min="1e-5"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="stone_count" valueReference="1" causality="parameter" variability="fixed"
                    description="Number of stepping stones in use (2..32): the robot starts on stone 0 and stops on stone stone_count-1">
      <Integer start="2" min="2" max="32"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="stone[0].x" valueReference="2" causality="parameter" variability="fixed"
                    description="Stone 0: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="-0.75"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="stone[0].length" valueReference="3" causality="parameter" variability="fixed"
                    description="Stone 0: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="stone[1].x" valueReference="4" causality="parameter" variability="fixed"
                    description="Stone 1: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="stone[1].length" valueReference="5" causality="parameter" variability="fixed"
                    description="Stone 1: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="stone[2].x" valueReference="6" causality="parameter" variability="fixed"
                    description="Stone 2: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="stone[2].length" valueReference="7" causality="parameter" variability="fixed"
                    description="Stone 2: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="stone[3].x" valueReference="8" causality="parameter" variability="fixed"
                    description="Stone 3: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="stone[3].length" valueReference="9" causality="parameter" variability="fixed"
                    description="Stone 3: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="stone[4].x" valueReference="10" causality="parameter" variability="fixed"
                    description="Stone 4: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="stone[4].length" valueReference="11" causality="parameter" variability="fixed"
                    description="Stone 4: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="stone[5].x" valueReference="12" causality="parameter" variability="fixed"
                    description="Stone 5: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="stone[5].length" valueReference="13" causality="parameter" variability="fixed"
                    description="Stone 5: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="stone[6].x" valueReference="14" causality="parameter" variability="fixed"
                    description="Stone 6: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="stone[6].length" valueReference="15" causality="parameter" variability="fixed"
                    description="Stone 6: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="stone[7].x" valueReference="16" causality="parameter" variability="fixed"
                    description="Stone 7: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="stone[7].length" valueReference="17" causality="parameter" variability="fixed"
                    description="Stone 7: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="stone[8].x" valueReference="18" causality="parameter" variability="fixed"
                    description="Stone 8: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="stone[8].length" valueReference="19" causality="parameter" variability="fixed"
                    description="Stone 8: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="stone[9].x" valueReference="20" causality="parameter" variability="fixed"
                    description="Stone 9: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="stone[9].length" valueReference="21" causality="parameter" variability="fixed"
                    description="Stone 9: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="stone[10].x" valueReference="22" causality="parameter" variability="fixed"
                    description="Stone 10: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="stone[10].length" valueReference="23" causality="parameter" variability="fixed"
                    description="Stone 10: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="stone[11].x" valueReference="24" causality="parameter" variability="fixed"
                    description="Stone 11: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="stone[11].length" valueReference="25" causality="parameter" variability="fixed"
                    description="Stone 11: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="stone[12].x" valueReference="26" causality="parameter" variability="fixed"
                    description="Stone 12: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="stone[12].length" valueReference="27" causality="parameter" variability="fixed"
                    description="Stone 12: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="stone[13].x" valueReference="28" causality="parameter" variability="fixed"
                    description="Stone 13: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="stone[13].length" valueReference="29" causality="parameter" variability="fixed"
                    description="Stone 13: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="stone[14].x" valueReference="30" causality="parameter" variability="fixed"
                    description="Stone 14: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="stone[14].length" valueReference="31" causality="parameter" variability="fixed"
                    description="Stone 14: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="stone[15].x" valueReference="32" causality="parameter" variability="fixed"
                    description="Stone 15: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="stone[15].length" valueReference="33" causality="parameter" variability="fixed"
                    description="Stone 15: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="stone[16].x" valueReference="34" causality="parameter" variability="fixed"
                    description="Stone 16: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="stone[16].length" valueReference="35" causality="parameter" variability="fixed"
                    description="Stone 16: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="stone[17].x" valueReference="36" causality="parameter" variability="fixed"
                    description="Stone 17: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="stone[17].length" valueReference="37" causality="parameter" variability="fixed"
                    description="Stone 17: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="stone[18].x" valueReference="38" causality="parameter" variability="fixed"
                    description="Stone 18: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="stone[18].length" valueReference="39" causality="parameter" variability="fixed"
                    description="Stone 18: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="stone[19].x" valueReference="40" causality="parameter" variability="fixed"
                    description="Stone 19: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="stone[19].length" valueReference="41" causality="parameter" variability="fixed"
                    description="Stone 19: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="stone[20].x" valueReference="42" causality="parameter" variability="fixed"
                    description="Stone 20: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="stone[20].length" valueReference="43" causality="parameter" variability="fixed"
                    description="Stone 20: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="stone[21].x" valueReference="44" causality="parameter" variability="fixed"
                    description="Stone 21: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="stone[21].length" valueReference="45" causality="parameter" variability="fixed"
                    description="Stone 21: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="stone[22].x" valueReference="46" causality="parameter" variability="fixed"
                    description="Stone 22: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="stone[22].length" valueReference="47" causality="parameter" variability="fixed"
                    description="Stone 22: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="stone[23].x" valueReference="48" causality="parameter" variability="fixed"
                    description="Stone 23: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="stone[23].length" valueReference="49" causality="parameter" variability="fixed"
                    description="Stone 23: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="stone[24].x" valueReference="50" causality="parameter" variability="fixed"
                    description="Stone 24: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="stone[24].length" valueReference="51" causality="parameter" variability="fixed"
                    description="Stone 24: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="stone[25].x" valueReference="52" causality="parameter" variability="fixed"
                    description="Stone 25: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="stone[25].length" valueReference="53" causality="parameter" variability="fixed"
                    description="Stone 25: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="stone[26].x" valueReference="54" causality="parameter" variability="fixed"
                    description="Stone 26: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="stone[26].length" valueReference="55" causality="parameter" variability="fixed"
                    description="Stone 26: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="stone[27].x" valueReference="56" causality="parameter" variability="fixed"
                    description="Stone 27: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="stone[27].length" valueReference="57" causality="parameter" variability="fixed"
                    description="Stone 27: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="stone[28].x" valueReference="58" causality="parameter" variability="fixed"
                    description="Stone 28: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="stone[28].length" valueReference="59" causality="parameter" variability="fixed"
                    description="Stone 28: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="stone[29].x" valueReference="60" causality="parameter" variability="fixed"
                    description="Stone 29: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="stone[29].length" valueReference="61" causality="parameter" variability="fixed"
                    description="Stone 29: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="stone[30].x" valueReference="62" causality="parameter" variability="fixed"
                    description="Stone 30: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="stone[30].length" valueReference="63" causality="parameter" variability="fixed"
                    description="Stone 30: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="stone[31].x" valueReference="64" causality="parameter" variability="fixed"
                    description="Stone 31: x of its rear (left) edge, as the robot knows it (no height)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="stone[31].length" valueReference="65" causality="parameter" variability="fixed"
                    description="Stone 31: length along x (&gt; 0 for stones in use)">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="foot_spacing" valueReference="66" causality="parameter" variability="fixed"
                    description="Distance d between the front and rear foot targets on a stone (the gait library's d)">
      <Real unit="m" start="0.366" min="0.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="landing_zone" valueReference="67" causality="parameter" variability="fixed"
                    description="The foot targets are centred on the first min(length, landing_zone) of a stone">
      <Real unit="m" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="kp_stance_hip" valueReference="68" causality="parameter" variability="fixed"
                    description="Joint PD stiffness of the hip motors of stance legs, (12), per motor">
      <Real unit="N.m/rad" start="50.0" min="0.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="kp_stance_knee" valueReference="69" causality="parameter" variability="fixed"
                    description="Joint PD stiffness of the knee motors of stance legs, (12), per motor">
      <Real unit="N.m/rad" start="50.0" min="0.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="kd_stance_hip" valueReference="70" causality="parameter" variability="fixed"
                    description="Joint PD damping of the hip motors of stance legs, (12), per motor">
      <Real unit="N.m.s/rad" start="6.0" min="0.0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="kd_stance_knee" valueReference="71" causality="parameter" variability="fixed"
                    description="Joint PD damping of the knee motors of stance legs, (12), per motor">
      <Real unit="N.m.s/rad" start="6.0" min="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="kp_swing_hip" valueReference="72" causality="parameter" variability="fixed"
                    description="Joint PD stiffness of the hip motors of swing legs, per motor">
      <Real unit="N.m/rad" start="60.0" min="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="kp_swing_knee" valueReference="73" causality="parameter" variability="fixed"
                    description="Joint PD stiffness of the knee motors of swing legs, per motor">
      <Real unit="N.m/rad" start="60.0" min="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="kd_swing_hip" valueReference="74" causality="parameter" variability="fixed"
                    description="Joint PD damping of the hip motors of swing legs, per motor">
      <Real unit="N.m.s/rad" start="4.5" min="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="kd_swing_knee" valueReference="75" causality="parameter" variability="fixed"
                    description="Joint PD damping of the knee motors of swing legs, per motor">
      <Real unit="N.m.s/rad" start="4.5" min="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="kp_cartesian_x" valueReference="76" causality="parameter" variability="fixed"
                    description="Cartesian swing PD stiffness along world x, per foot">
      <Real unit="N/m" start="1500.0" min="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="kp_cartesian_z" valueReference="77" causality="parameter" variability="fixed"
                    description="Cartesian swing PD stiffness along world z, per foot">
      <Real unit="N/m" start="1500.0" min="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="kd_cartesian_x" valueReference="78" causality="parameter" variability="fixed"
                    description="Cartesian swing PD damping along world x, per foot">
      <Real unit="N.s/m" start="15.0" min="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="kd_cartesian_z" valueReference="79" causality="parameter" variability="fixed"
                    description="Cartesian swing PD damping along world z, per foot">
      <Real unit="N.s/m" start="15.0" min="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="mpc_enabled" valueReference="80" causality="parameter" variability="fixed"
                    description="Apply the MPC compensation (10); false: the paper's joint-PD-only baseline">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="retime" valueReference="81" causality="parameter" variability="fixed"
                    description="Re-time the reference to the actual rear touchdown of each landing">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="settle_time" valueReference="82" causality="parameter" variability="fixed"
                    description="Standing time before the start gait">
      <Real unit="s" start="0.2" min="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="max_rear_wait" valueReference="83" causality="parameter" variability="fixed"
                    description="Longest hold of the reference waiting for a late rear touchdown">
      <Real unit="s" start="0.03" min="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="touchdown_window" valueReference="84" causality="parameter" variability="fixed"
                    description="A front touchdown ends a flight from this long before the pre-landing configuration on">
      <Real unit="s" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="base_x" valueReference="85" causality="input" variability="continuous"
                    description="Trunk-origin x in the world (plant output)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="base_z" valueReference="86" causality="input" variability="continuous"
                    description="Trunk-origin z in the world (plant output)">
      <Real unit="m" start="0.27"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="base_pitch" valueReference="87" causality="input" variability="continuous"
                    description="Trunk pitch about +y (positive: nose down) (plant output)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="base_vx" valueReference="88" causality="input" variability="continuous"
                    description="Trunk-origin velocity x (plant output)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="base_vz" valueReference="89" causality="input" variability="continuous"
                    description="Trunk-origin velocity z (plant output)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="base_pitch_rate" valueReference="90" causality="input" variability="continuous"
                    description="Trunk pitch rate (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="q_front_hip" valueReference="91" causality="input" variability="continuous"
                    description="Joint angle of the front hip pair (plant output)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="q_front_knee" valueReference="92" causality="input" variability="continuous"
                    description="Joint angle of the front knee pair (plant output)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="q_rear_hip" valueReference="93" causality="input" variability="continuous"
                    description="Joint angle of the rear hip pair (plant output)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="q_rear_knee" valueReference="94" causality="input" variability="continuous"
                    description="Joint angle of the rear knee pair (plant output)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="dq_front_hip" valueReference="95" causality="input" variability="continuous"
                    description="Joint rate of the front hip pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="dq_front_knee" valueReference="96" causality="input" variability="continuous"
                    description="Joint rate of the front knee pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="dq_rear_hip" valueReference="97" causality="input" variability="continuous"
                    description="Joint rate of the rear hip pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="dq_rear_knee" valueReference="98" causality="input" variability="continuous"
                    description="Joint rate of the rear knee pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="contact_front" valueReference="99" causality="input" variability="discrete"
                    description="Front feet touch the terrain (plant output)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="contact_rear" valueReference="100" causality="input" variability="discrete"
                    description="Rear feet touch the terrain (plant output)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="f_front_x" valueReference="101" causality="input" variability="continuous"
                    description="f*_MPC, front foot pair, world x (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="f_front_z" valueReference="102" causality="input" variability="continuous"
                    description="f*_MPC, front foot pair, world z (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="f_rear_x" valueReference="103" causality="input" variability="continuous"
                    description="f*_MPC, rear foot pair, world x (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="f_rear_z" valueReference="104" causality="input" variability="continuous"
                    description="f*_MPC, rear foot pair, world z (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="f_ref_front_x" valueReference="105" causality="input" variability="continuous"
                    description="f_d the MPC used, front foot pair, world x (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="f_ref_front_z" valueReference="106" causality="input" variability="continuous"
                    description="f_d the MPC used, front foot pair, world z (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="f_ref_rear_x" valueReference="107" causality="input" variability="continuous"
                    description="f_d the MPC used, rear foot pair, world x (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="f_ref_rear_z" valueReference="108" causality="input" variability="continuous"
                    description="f_d the MPC used, rear foot pair, world z (MPC output)">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="tau_front_hip" valueReference="109" causality="output" variability="discrete" initial="calculated"
                    description="Torque command of each front hip motor (left and right alike): with motor_pd the feed-forward the motor adds to its own joint PD (tau_d and (10) for stance legs, tau_d for swing legs, tau_d and the Cartesian PD for landing legs), without it the whole (11) including the joint PD; saturated at +-33.5 N.m">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="tau_front_knee" valueReference="110" causality="output" variability="discrete" initial="calculated"
                    description="Torque command of each front knee motor (left and right alike): with motor_pd the feed-forward the motor adds to its own joint PD (tau_d and (10) for stance legs, tau_d for swing legs, tau_d and the Cartesian PD for landing legs), without it the whole (11) including the joint PD; saturated at +-33.5 N.m">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="tau_rear_hip" valueReference="111" causality="output" variability="discrete" initial="calculated"
                    description="Torque command of each rear hip motor (left and right alike): with motor_pd the feed-forward the motor adds to its own joint PD (tau_d and (10) for stance legs, tau_d for swing legs, tau_d and the Cartesian PD for landing legs), without it the whole (11) including the joint PD; saturated at +-33.5 N.m">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="tau_rear_knee" valueReference="112" causality="output" variability="discrete" initial="calculated"
                    description="Torque command of each rear knee motor (left and right alike): with motor_pd the feed-forward the motor adds to its own joint PD (tau_d and (10) for stance legs, tau_d for swing legs, tau_d and the Cartesian PD for landing legs), without it the whole (11) including the joint PD; saturated at +-33.5 N.m">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="gait_kind" valueReference="113" causality="output" variability="discrete" initial="calculated"
                    description="Gait being played: 1 start, 2 periodic, 3 stop">
      <Integer/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="jump_distance" valueReference="114" causality="output" variability="discrete" initial="calculated"
                    description="Distance D of the interpolated gait (3a)-(3b)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="gait_time" valueReference="115" causality="output" variability="discrete" initial="calculated"
                    description="Time in the gait, 0 at its first knot">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="gait_origin_x" valueReference="116" causality="output" variability="discrete" initial="calculated"
                    description="World x of the gait frame origin">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="gait_origin_z" valueReference="117" causality="output" variability="discrete" initial="calculated"
                    description="World z of the gait frame origin (stone top as measured at touchdown)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="gait_hold" valueReference="118" causality="output" variability="discrete" initial="calculated"
                    description="The gait reference is frozen at gait_time">
      <Boolean/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="gait_seq" valueReference="119" causality="output" variability="discrete" initial="calculated"
                    description="Schedule event counter: changes at every gait change and touchdown">
      <Integer/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="stone_index" valueReference="120" causality="output" variability="discrete" initial="calculated"
                    description="The stone the robot stands on (or last stood on) in the schedule">
      <Integer/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="jumps" valueReference="121" causality="output" variability="discrete" initial="calculated"
                    description="Jumps whose front feet touched down on their planned stone">
      <Integer/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="done" valueReference="122" causality="output" variability="discrete" initial="calculated"
                    description="Standing on the last stone after every planned landing (false after a failure)">
      <Boolean/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="distance_clamped" valueReference="123" causality="output" variability="discrete" initial="calculated"
                    description="The measured D_step was outside the gait library and clamped to it">
      <Boolean/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="landing_error" valueReference="124" causality="output" variability="discrete" initial="calculated"
                    description="Front foot x at its last touchdown minus its target (0 before the first touchdown)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="leg_mode_front" valueReference="125" causality="output" variability="discrete" initial="calculated"
                    description="Front leg: 0 stance, 1 swing, 2 landing (Cartesian PD)">
      <Integer/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="leg_mode_rear" valueReference="126" causality="output" variability="discrete" initial="calculated"
                    description="Rear leg: 0 stance, 1 swing, 2 landing (Cartesian PD)">
      <Integer/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="tau_saturated" valueReference="127" causality="output" variability="discrete" initial="calculated"
                    description="A motor command was clipped at +-33.5 N.m">
      <Boolean/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="q_des_front_hip" valueReference="128" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint q_J,d of each front hip motor (the gait reference); with motor_pd the motor closes the PD, else 0 gains are sent and tau_* includes the PD">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="q_des_front_knee" valueReference="129" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint q_J,d of each front knee motor (the gait reference); with motor_pd the motor closes the PD, else 0 gains are sent and tau_* includes the PD">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="q_des_rear_hip" valueReference="130" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint q_J,d of each rear hip motor (the gait reference); with motor_pd the motor closes the PD, else 0 gains are sent and tau_* includes the PD">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="q_des_rear_knee" valueReference="131" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint q_J,d of each rear knee motor (the gait reference); with motor_pd the motor closes the PD, else 0 gains are sent and tau_* includes the PD">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="dq_des_front_hip" valueReference="132" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint of the joint rate of each front hip motor">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="dq_des_front_knee" valueReference="133" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint of the joint rate of each front knee motor">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="dq_des_rear_hip" valueReference="134" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint of the joint rate of each rear hip motor">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="dq_des_rear_knee" valueReference="135" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD setpoint of the joint rate of each rear knee motor">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="kp_front_hip" valueReference="136" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD stiffness of each front hip motor (per motor: half the sagittal gain); 0 for a landing leg or without motor_pd">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="kp_front_knee" valueReference="137" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD stiffness of each front knee motor (per motor: half the sagittal gain); 0 for a landing leg or without motor_pd">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="kp_rear_hip" valueReference="138" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD stiffness of each rear hip motor (per motor: half the sagittal gain); 0 for a landing leg or without motor_pd">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="kp_rear_knee" valueReference="139" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD stiffness of each rear knee motor (per motor: half the sagittal gain); 0 for a landing leg or without motor_pd">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="kd_front_hip" valueReference="140" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD damping of each front hip motor (per motor); 0 for a landing leg or without motor_pd">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="kd_front_knee" valueReference="141" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD damping of each front knee motor (per motor); 0 for a landing leg or without motor_pd">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="kd_rear_hip" valueReference="142" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD damping of each rear hip motor (per motor); 0 for a landing leg or without motor_pd">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="kd_rear_knee" valueReference="143" causality="output" variability="discrete" initial="calculated"
                    description="Joint PD damping of each rear knee motor (per motor); 0 for a landing leg or without motor_pd">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="motor_pd" valueReference="144" causality="parameter" variability="fixed"
                    description="The joint PD (12) is closed by the motor drivers (tau_* is the feed-forward, q_des_*/dq_des_*/kp_*/kd_* the PD), as on the A1, so actuation latency does not delay the PD loop; false: the tracker closes it and sends pure torques">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="failed" valueReference="145" causality="output" variability="discrete" initial="calculated"
                    description="The jumps were abandoned (failure_code says why) and the robot stops where it is instead of jumping on">
      <Boolean/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="failure_code" valueReference="146" causality="output" variability="discrete" initial="calculated"
                    description="Why the jumps were abandoned: 0 none, 1 the front feet touched down off the planned stone, 2 the rear feet of a landing touched down off the stone the front feet landed on, 3 with a foot on the ground the trunk sank more than fall_drop below its reference">
      <Integer/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="fall_drop" valueReference="147" causality="parameter" variability="fixed"
                    description="How far the trunk may sink below its reference with a foot on the ground before the jumps are abandoned (failure_code 3) and the robot stands up where it is">
      <Real unit="m" start="0.08" min="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="recentre_stop" valueReference="148" causality="parameter" variability="fixed"
                    description="At the stop gait's rear touchdown, centre its standing reference on the measured feet rather than on the front foot alone (after a short landing the front-anchored reference puts the rear foot off the stone's rear edge)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="front_landing_lead" valueReference="149" causality="parameter" variability="fixed"
                    description="How far ahead in time the landing front foot's desired x runs on the gait's foot trajectory, so that it is over the target before the planned touchdown and comes down onto it on a stone higher or lower than planned (0: the trajectory as planned)">
      <Real unit="s" start="0.03" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="rear_landing_follow" valueReference="150" causality="parameter" variability="fixed"
                    description="How far (0 to 1) the rear foot of a landing moves its target from the stone's rear target towards one foot spacing behind where the front foot stands (0: the stone's target)">
      <Real start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="rear_landing_edge_margin" valueReference="151" causality="parameter" variability="fixed"
                    description="Closest the moved rear landing target comes to the stone's rear edge">
      <Real unit="m" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="trunk_impedance" valueReference="152" causality="parameter" variability="fixed"
                    description="Add the 1 kHz trunk impedance between MPC solves on the legs in contact: a vertical force towards the reference height and a force pair towards the reference pitch, on top of the MPC's held correction (off: the MPC's correction alone, as in the paper; never applied with mpc_enabled off)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="trunk_kp_height" valueReference="153" causality="parameter" variability="fixed"
                    description="Height stiffness of the trunk impedance (the whole robot: summed over the feet in contact)">
      <Real unit="N/m" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="trunk_kd_height" valueReference="154" causality="parameter" variability="fixed"
                    description="Height damping of the trunk impedance (whole robot)">
      <Real unit="N.s/m" start="300.0" min="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="trunk_max_force" valueReference="155" causality="parameter" variability="fixed"
                    description="Largest upward force of the trunk impedance's height term, summed over the feet (it never pulls down)">
      <Real unit="N" start="400.0" min="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="trunk_kp_pitch" valueReference="156" causality="parameter" variability="fixed"
                    description="Pitch stiffness of the trunk impedance (applied as a force pair on the front and rear feet when both are down)">
      <Real unit="N.m/rad" start="200.0" min="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="trunk_kd_pitch" valueReference="157" causality="parameter" variability="fixed"
                    description="Pitch damping of the trunk impedance">
      <Real unit="N.m.s/rad" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="trunk_max_pitch_force" valueReference="158" causality="parameter" variability="fixed"
                    description="Largest force of the trunk impedance's pitch term on each foot">
      <Real unit="N" start="40.0" min="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="rear_knee_clearance" valueReference="159" causality="parameter" variability="fixed"
                    description="After a step down of at least rear_knee_step_down (both footholds measured), the rear foot of a landing comes down at least this far past the front edge of the stone it took off from, so that its trailing knee does not meet that edge (0: off)">
      <Real unit="m" start="0.22" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="rear_knee_step_down" valueReference="160" causality="parameter" variability="fixed"
                    description="Step down (take-off foothold height minus landing foothold height, both measured by the robot) from which rear_knee_clearance applies">
      <Real unit="m" start="0.07" min="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="recover_short" valueReference="161" causality="parameter" variability="fixed"
                    description="A front landing more than this short of its target on a middle stone is finished with the stop gait, and the robot starts again from standing there instead of jumping on from a cramped stance (0: never)">
      <Real unit="m" start="0.04" min="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="slip_distance" valueReference="162" causality="parameter" variability="fixed"
                    description="Slip detector: a stance foot whose contact point slides this far while it pushes (longer than slip_settle in contact, more than slip_load of normal force from the measured motor torques) switches the gait playing (at the same gait time) and every later one to the low-friction library in resources/low_friction/, and the MPC to its low-friction cone, for the rest of the run (0: never)">
      <Real unit="m" start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="slip_settle" valueReference="163" causality="parameter" variability="fixed"
                    description="Slip detector: time in contact before a foot's slide counts (touchdown skid and impact are over)">
      <Real unit="s" start="0.03" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="slip_load" valueReference="164" causality="parameter" variability="fixed"
                    description="Slip detector: normal force per sagittal foot pair, f = -J^-T tau from the measured motor torques, above which a foot pushes">
      <Real unit="N" start="50.0" min="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="tau_measured_front_hip" valueReference="165" causality="input" variability="continuous"
                    description="Measured torque of a front hip motor (the motor's estimate, tauEst; the plant's tau_applied_front_hip), for the slip detector; 0 when not connected, which never fires it">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="tau_measured_front_knee" valueReference="166" causality="input" variability="continuous"
                    description="Measured torque of a front knee motor (tauEst; the plant's tau_applied_front_knee), for the slip detector">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="tau_measured_rear_hip" valueReference="167" causality="input" variability="continuous"
                    description="Measured torque of a rear hip motor (tauEst; the plant's tau_applied_rear_hip), for the slip detector">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="tau_measured_rear_knee" valueReference="168" causality="input" variability="continuous"
                    description="Measured torque of a rear knee motor (tauEst; the plant's tau_applied_rear_knee), for the slip detector">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="gait_low_friction" valueReference="169" causality="output" variability="discrete" initial="calculated"
                    description="The gait being played comes from the low-friction library (resources/low_friction/, planned for friction 0.5): a stance foot slid earlier in the run (see slip_distance). The MPC plays the same library and narrows its friction cone">
      <Boolean/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="slip_max_friction" valueReference="170" causality="parameter" variability="fixed"
                    description="Slip detector: a slide fires only if the friction coefficient it reveals (the ratio of tangential to normal force from the measured torques over the slide; a sliding contact carries |fx| = mu fz) is below this; it reads 0.06-0.08 high">
      <Real start="0.7" min="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="slip_memory" valueReference="171" causality="parameter" variability="fixed"
                    description="Slip detector: time constant with which a foot's slide is forgotten, so that a slow creep through a long push does not add up to slip_distance">
      <Real unit="s" start="0.2" min="0.001"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="jump_distance_bias" valueReference="172" causality="parameter" variability="fixed"
                    description="Added to every aimed jump distance D_step (3b) while the landing feet still aim at their stone targets (the landing shift takes it up), so that only the trunk's flight is planned longer: for a plant whose push-off falls short of the gait's (soft feet, joint friction and rotor inertia the gait library was not planned with); 0 on the planar plant">
      <Real unit="m" start="0.0" min="-0.1" max="0.1"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="stance_torque_waits_for_contact" valueReference="173" causality="parameter" variability="fixed"
                    description="A landing leg whose reference is already in stance but whose foot is not down yet keeps the gait's last flight torque instead of the stance torque tau_d, which is meant for a loaded leg and, on a leg in the air, drives the foot into the stone (false: tau_d as scheduled)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="lateral_control" valueReference="174" causality="parameter" variability="fixed"
                    description="The per-motor outputs (tau_FR_abduction, ...) carry the lateral, roll and yaw laws (fmu_controller::lateral: a corrective wrench on the stance feet from the measured base_y, base_roll, base_yaw and their rates, the abduction holding each foot under its hip); false: each pair&apos;s command to both its motors and the abduction motors held at 0 by abduction_kp, abduction_kd, as the 3D plant maps the planar outputs">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="abduction_kp" valueReference="175" causality="parameter" variability="fixed"
                    description="Abduction joint PD stiffness of the per-motor outputs, per motor">
      <Real unit="N.m/rad" start="40.0" min="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="abduction_kd" valueReference="176" causality="parameter" variability="fixed"
                    description="Abduction joint PD damping of the per-motor outputs, per motor">
      <Real unit="N.m.s/rad" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="lateral_kp" valueReference="177" causality="parameter" variability="fixed"
                    description="Lateral law: stiffness of the lateral force on the stance feet towards lateral_y_ref">
      <Real unit="N/m" start="150.0" min="0.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="lateral_kd" valueReference="178" causality="parameter" variability="fixed"
                    description="Lateral law: damping of the lateral force on base_vy">
      <Real unit="N.s/m" start="80.0" min="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="roll_kp" valueReference="179" causality="parameter" variability="fixed"
                    description="Roll law: stiffness of the roll moment from differential normal forces of the left and right stance feet">
      <Real unit="N.m/rad" start="30.0" min="0.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="roll_kd" valueReference="180" causality="parameter" variability="fixed"
                    description="Roll law: damping on base_roll_rate">
      <Real unit="N.m.s/rad" start="5.0" min="0.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="yaw_kp" valueReference="181" causality="parameter" variability="fixed"
                    description="Yaw law: stiffness of the yaw moment from differential fore-aft forces of the left and right stance feet (the course runs along x: yaw 0)">
      <Real unit="N.m/rad" start="30.0" min="0.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="yaw_kd" valueReference="182" causality="parameter" variability="fixed"
                    description="Yaw law: damping on base_yaw_rate">
      <Real unit="N.m.s/rad" start="6.0" min="0.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="lateral_max_tangential" valueReference="183" causality="parameter" variability="fixed"
                    description="Largest fore-aft or lateral force the laws add to a stance foot, as a fraction of its normal load">
      <Real start="0.3333333333333333" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="lateral_max_normal" valueReference="184" causality="parameter" variability="fixed"
                    description="Largest normal force the roll law adds to or takes from a stance foot, as a fraction of its normal load">
      <Real start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="lateral_y_ref" valueReference="185" causality="parameter" variability="fixed"
                    description="Lateral reference of the trunk: the stones&apos; centre line">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="base_y" valueReference="186" causality="input" variability="continuous"
                    description="Trunk lateral position (world y, to the left), e.g. the 3D plant&apos;s base_y; 0 when not connected">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="base_vy" valueReference="187" causality="input" variability="continuous"
                    description="Trunk lateral velocity">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="base_roll" valueReference="188" causality="input" variability="continuous"
                    description="Trunk roll (ZYX), positive with the left side up">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="base_yaw" valueReference="189" causality="input" variability="continuous"
                    description="Trunk yaw (ZYX), positive with the nose to the left">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="base_roll_rate" valueReference="190" causality="input" variability="continuous"
                    description="Trunk roll rate">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="base_yaw_rate" valueReference="191" causality="input" variability="continuous"
                    description="Trunk yaw rate">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="q_FR_abduction" valueReference="192" causality="input" variability="continuous"
                    description="Joint angle of motor FR_abduction (the 3D plant&apos;s q_FR_abduction), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="q_FR_thigh" valueReference="193" causality="input" variability="continuous"
                    description="Joint angle of motor FR_thigh (the 3D plant&apos;s q_FR_thigh), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="q_FR_calf" valueReference="194" causality="input" variability="continuous"
                    description="Joint angle of motor FR_calf (the 3D plant&apos;s q_FR_calf), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="q_FL_abduction" valueReference="195" causality="input" variability="continuous"
                    description="Joint angle of motor FL_abduction (the 3D plant&apos;s q_FL_abduction), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="q_FL_thigh" valueReference="196" causality="input" variability="continuous"
                    description="Joint angle of motor FL_thigh (the 3D plant&apos;s q_FL_thigh), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="q_FL_calf" valueReference="197" causality="input" variability="continuous"
                    description="Joint angle of motor FL_calf (the 3D plant&apos;s q_FL_calf), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="q_RR_abduction" valueReference="198" causality="input" variability="continuous"
                    description="Joint angle of motor RR_abduction (the 3D plant&apos;s q_RR_abduction), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="q_RR_thigh" valueReference="199" causality="input" variability="continuous"
                    description="Joint angle of motor RR_thigh (the 3D plant&apos;s q_RR_thigh), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="q_RR_calf" valueReference="200" causality="input" variability="continuous"
                    description="Joint angle of motor RR_calf (the 3D plant&apos;s q_RR_calf), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="q_RL_abduction" valueReference="201" causality="input" variability="continuous"
                    description="Joint angle of motor RL_abduction (the 3D plant&apos;s q_RL_abduction), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="q_RL_thigh" valueReference="202" causality="input" variability="continuous"
                    description="Joint angle of motor RL_thigh (the 3D plant&apos;s q_RL_thigh), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="q_RL_calf" valueReference="203" causality="input" variability="continuous"
                    description="Joint angle of motor RL_calf (the 3D plant&apos;s q_RL_calf), for the per-motor outputs">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="contact_FR" valueReference="204" causality="input" variability="discrete"
                    description="Foot FR on the ground (the 3D plant&apos;s contact_FR), for the per-motor outputs">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="contact_FL" valueReference="205" causality="input" variability="discrete"
                    description="Foot FL on the ground (the 3D plant&apos;s contact_FL), for the per-motor outputs">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="contact_RR" valueReference="206" causality="input" variability="discrete"
                    description="Foot RR on the ground (the 3D plant&apos;s contact_RR), for the per-motor outputs">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="contact_RL" valueReference="207" causality="input" variability="discrete"
                    description="Foot RL on the ground (the 3D plant&apos;s contact_RL), for the per-motor outputs">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="tau_FR_abduction" valueReference="208" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FR_abduction, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FR_abduction with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="q_des_FR_abduction" valueReference="209" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FR_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="dq_des_FR_abduction" valueReference="210" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FR_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="kp_FR_abduction" valueReference="211" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FR_abduction">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="kd_FR_abduction" valueReference="212" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FR_abduction">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="tau_FR_thigh" valueReference="213" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FR_thigh, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FR_thigh with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="q_des_FR_thigh" valueReference="214" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FR_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="dq_des_FR_thigh" valueReference="215" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FR_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="kp_FR_thigh" valueReference="216" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FR_thigh">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="kd_FR_thigh" valueReference="217" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FR_thigh">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="tau_FR_calf" valueReference="218" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FR_calf, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FR_calf with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="q_des_FR_calf" valueReference="219" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FR_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="dq_des_FR_calf" valueReference="220" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FR_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="kp_FR_calf" valueReference="221" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FR_calf">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="kd_FR_calf" valueReference="222" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FR_calf">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="tau_FL_abduction" valueReference="223" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FL_abduction, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FL_abduction with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="q_des_FL_abduction" valueReference="224" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FL_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="dq_des_FL_abduction" valueReference="225" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FL_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="kp_FL_abduction" valueReference="226" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FL_abduction">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="kd_FL_abduction" valueReference="227" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FL_abduction">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="tau_FL_thigh" valueReference="228" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FL_thigh, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FL_thigh with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="q_des_FL_thigh" valueReference="229" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="dq_des_FL_thigh" valueReference="230" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="kp_FL_thigh" valueReference="231" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FL_thigh">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="kd_FL_thigh" valueReference="232" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FL_thigh">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="tau_FL_calf" valueReference="233" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor FL_calf, saturated at +-33.5 N.m (the 3D plant&apos;s tau_FL_calf with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="q_des_FL_calf" valueReference="234" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor FL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="dq_des_FL_calf" valueReference="235" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor FL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="kp_FL_calf" valueReference="236" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor FL_calf">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="kd_FL_calf" valueReference="237" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor FL_calf">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="tau_RR_abduction" valueReference="238" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RR_abduction, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RR_abduction with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="q_des_RR_abduction" valueReference="239" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RR_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="dq_des_RR_abduction" valueReference="240" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RR_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="kp_RR_abduction" valueReference="241" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RR_abduction">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="kd_RR_abduction" valueReference="242" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RR_abduction">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="tau_RR_thigh" valueReference="243" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RR_thigh, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RR_thigh with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="q_des_RR_thigh" valueReference="244" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RR_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="dq_des_RR_thigh" valueReference="245" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RR_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="kp_RR_thigh" valueReference="246" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RR_thigh">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="kd_RR_thigh" valueReference="247" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RR_thigh">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="tau_RR_calf" valueReference="248" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RR_calf, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RR_calf with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="q_des_RR_calf" valueReference="249" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RR_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="dq_des_RR_calf" valueReference="250" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RR_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="kp_RR_calf" valueReference="251" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RR_calf">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="kd_RR_calf" valueReference="252" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RR_calf">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="tau_RL_abduction" valueReference="253" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RL_abduction, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RL_abduction with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="q_des_RL_abduction" valueReference="254" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RL_abduction">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="dq_des_RL_abduction" valueReference="255" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RL_abduction">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="kp_RL_abduction" valueReference="256" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RL_abduction">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="kd_RL_abduction" valueReference="257" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RL_abduction">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="tau_RL_thigh" valueReference="258" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RL_thigh, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RL_thigh with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="q_des_RL_thigh" valueReference="259" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RL_thigh">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="dq_des_RL_thigh" valueReference="260" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RL_thigh">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="kp_RL_thigh" valueReference="261" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RL_thigh">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="kd_RL_thigh" valueReference="262" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RL_thigh">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="tau_RL_calf" valueReference="263" causality="output" variability="continuous" initial="calculated"
                    description="Feed-forward torque of motor RL_calf, saturated at +-33.5 N.m (the 3D plant&apos;s tau_RL_calf with per_motor_command)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="q_des_RL_calf" valueReference="264" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint q_d of motor RL_calf">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="dq_des_RL_calf" valueReference="265" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD setpoint dq_d of motor RL_calf">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="kp_RL_calf" valueReference="266" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD stiffness of motor RL_calf">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="kd_RL_calf" valueReference="267" causality="output" variability="continuous" initial="calculated"
                    description="Joint PD damping of motor RL_calf">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="rear_landing_reach" valueReference="268" causality="parameter" variability="fixed"
                    description="From the front touchdown until the rear foot is down, the rear foot of a landing is aimed this far below where the reference posture puts it, so that it comes down earlier, before the trunk's nose-up turn after the front landing has sped its hip up (0: the posture)">
      <Real unit="m" start="0.0" min="0.0" max="0.1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <!-- The torques depend directly on the plant state and on the MPC forces; the schedule
           outputs only on the plant state, so Tracker -> MPC -> Tracker is no algebraic loop. -->
      <Unknown index="110" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="111" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="112" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="113" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="114" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="115" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="116" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="117" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="118" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="119" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="120" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="121" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="122" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="123" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="124" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="125" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="126" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="127" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="128" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="129" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="130" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="131" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="132" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="133" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="134" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="135" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="136" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="137" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="138" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="139" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="140" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="141" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="142" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="143" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="144" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="146" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="147" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="170" dependencies="86 87 88 92 93 94 95 100 101"/>
      <!-- The per-motor commands also depend on the 3D inputs. -->
      <Unknown index="209" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="210" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="211" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="212" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="213" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="214" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="215" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="216" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="217" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="218" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="219" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="220" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="221" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="222" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="223" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="224" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="225" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="226" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="227" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="228" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="229" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="230" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="231" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="232" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="233" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="234" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="235" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="236" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="237" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="238" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="239" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="240" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="241" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="242" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="243" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="244" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="245" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="246" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="247" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="248" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="249" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="250" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="251" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="252" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="253" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="254" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="255" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="256" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="257" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="258" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="259" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="260" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="261" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="262" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="263" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="264" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="265" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="266" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="267" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="268" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
    </Outputs>
    <InitialUnknowns>
      <!-- At initialization the outputs depend on the same inputs (and on the parameters). -->
      <Unknown index="110" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="111" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="112" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="113" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="114" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="115" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="116" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="117" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="118" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="119" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="120" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="121" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="122" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="123" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="124" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="125" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="126" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="127" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="128" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109"/>
      <Unknown index="129" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="130" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="131" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="132" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="133" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="134" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="135" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="136" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="137" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="138" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="139" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="140" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="141" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="142" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="143" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="144" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="146" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="147" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="170" dependencies="86 87 88 92 93 94 95 100 101"/>
      <Unknown index="209" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="210" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="211" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="212" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="213" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="214" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="215" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="216" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="217" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="218" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="219" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="220" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="221" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="222" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="223" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="224" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="225" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="226" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="227" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="228" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="229" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="230" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="231" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="232" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="233" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="234" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="235" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="236" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="237" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="238" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="239" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="240" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="241" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="242" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="243" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="244" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="245" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="246" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="247" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="248" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="249" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="250" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="251" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="252" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="253" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="254" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="255" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="256" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="257" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="258" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="259" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="260" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="261" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="262" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="263" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="264" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="265" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="266" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="267" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
      <Unknown index="268" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
