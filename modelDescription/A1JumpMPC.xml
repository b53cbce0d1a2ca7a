<?xml version="1.0" encoding="UTF-8"?>
<!-- A1JumpMPC: the 30 Hz MPC of the jumping controller (paper Section IV, (4)-(9)). The source of
     truth for the FMU's interface: fmu-controller/fmu-mpc/build.rs generates its Rust variable table
     from this file. Change the guid whenever the interface changes. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="A1JumpMPC"
  guid="{bf63adc9-0f4e-40b8-8e50-2ff8de8d76ab}"
  description="MPC of the A1 jumping controller: planar single rigid body (4)-(6) over the gait library reference, condensed QP (8)-(9) with friction cone (7c) and contact schedule (7d), solved by clarabel; carries the gait library in resources/"
  generationTool="fmi2::export (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="A1JumpMPC"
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
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="ms"><BaseUnit s="1" factor="0.001"/></Unit>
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

  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.033333333333333333"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="period" valueReference="0" causality="parameter" variability="fixed"
                    description="Sample period of the MPC; it solves at k*period on its own clock whatever the communication step (the paper: 30 Hz)">
      <Real unit="s" start="0.033333333333333333" min="1e-4"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="horizon" valueReference="1" causality="parameter" variability="fixed"
                    description="Horizon N (stages)">
      <Integer start="10" min="1" max="30"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="stage_duration" valueReference="2" causality="parameter" variability="fixed"
                    description="Length of one horizon stage (normally the period)">
      <Real unit="s" start="0.033333333333333333" min="1e-4"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="sigma_position" valueReference="3" causality="parameter" variability="fixed"
                    description="Bryson weight of (7a): accepted CoM position error (weight 1/sigma^2)">
      <Real unit="m" start="0.02" min="1e-6"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="sigma_pitch" valueReference="4" causality="parameter" variability="fixed"
                    description="Bryson weight: accepted pitch error">
      <Real unit="rad" start="0.2" min="1e-6"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="sigma_velocity" valueReference="5" causality="parameter" variability="fixed"
                    description="Bryson weight: accepted CoM velocity error">
      <Real unit="m/s" start="0.1" min="1e-6"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="sigma_pitch_rate" valueReference="6" causality="parameter" variability="fixed"
                    description="Bryson weight: accepted pitch-rate error (1.4 rad/s, loosened from 0.5 on Monte Carlo courses: README 'Robust jumping')">
      <Real unit="rad/s" start="1.4" min="1e-6"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="sigma_force" valueReference="7" causality="parameter" variability="fixed"
                    description="Bryson weight: accepted force deviation from the gait per sagittal foot pair">
      <Real unit="N" start="72.0" min="1e-6"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="terminal_weight_factor" valueReference="8" causality="parameter" variability="fixed"
                    description="Weights of the last stage relative to the others (dominant last stage)">
      <Real start="3.0" min="1e-6"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="friction_mu" valueReference="9" causality="parameter" variability="fixed"
                    description="Friction coefficient of the cone (7c) |Fx| &lt;= mu Fz">
      <Real start="0.6" min="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="fz_min" valueReference="10" causality="parameter" variability="fixed"
                    description="Minimum normal force of a sagittal foot pair in contact (7c)">
      <Real unit="N" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="fz_max" valueReference="11" causality="parameter" variability="fixed"
                    description="Maximum normal force of a sagittal foot pair in contact (7c)">
      <Real unit="N" start="700.0" min="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="state_reference" valueReference="12" causality="parameter" variability="fixed"
                    description="0: the gait states X_d; 1: the single-rigid-body rollout of the gait forces from the gait state now (zero correction at zero deviation)">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="max_iterations" valueReference="13" causality="parameter" variability="fixed"
                    description="Interior-point iteration limit per solve (deterministic budget)">
      <Integer start="50" min="1" max="1000"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="tolerance" valueReference="14" causality="parameter" variability="fixed"
                    description="clarabel feasibility and gap tolerance (scaled variables)">
      <Real start="1e-8" min="1e-14" max="1e-2"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="time_budget" valueReference="15" causality="parameter" variability="fixed"
                    description="Wall-clock budget of one solve, 0 for none (hardware only: a wall clock makes results depend on machine load)">
      <Real unit="s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="resolve_on_event" valueReference="16" causality="parameter" variability="fixed"
                    description="Also solve at a communication point between samples where gait_seq changed (touchdown): effective when stepped faster than its period; off by default (measured: it makes Case I fail under a 1 ms master, see fmu-controller docs)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="base_x" valueReference="17" causality="input" variability="continuous"
                    description="Trunk-origin x in the world (plant output)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="base_z" valueReference="18" causality="input" variability="continuous"
                    description="Trunk-origin z in the world (plant output)">
      <Real unit="m" start="0.27"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="base_pitch" valueReference="19" causality="input" variability="continuous"
                    description="Trunk pitch about +y (positive: nose down) (plant output)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="base_vx" valueReference="20" causality="input" variability="continuous"
                    description="Trunk-origin velocity x (plant output)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="base_vz" valueReference="21" causality="input" variability="continuous"
                    description="Trunk-origin velocity z (plant output)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="base_pitch_rate" valueReference="22" causality="input" variability="continuous"
                    description="Trunk pitch rate (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="q_front_hip" valueReference="23" causality="input" variability="continuous"
                    description="Joint angle of the front hip pair (plant output)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="q_front_knee" valueReference="24" causality="input" variability="continuous"
                    description="Joint angle of the front knee pair (plant output)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="q_rear_hip" valueReference="25" causality="input" variability="continuous"
                    description="Joint angle of the rear hip pair (plant output)">
      <Real unit="rad" start="0.9"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="q_rear_knee" valueReference="26" causality="input" variability="continuous"
                    description="Joint angle of the rear knee pair (plant output)">
      <Real unit="rad" start="-1.8"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="dq_front_hip" valueReference="27" causality="input" variability="continuous"
                    description="Joint rate of the front hip pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="dq_front_knee" valueReference="28" causality="input" variability="continuous"
                    description="Joint rate of the front knee pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="dq_rear_hip" valueReference="29" causality="input" variability="continuous"
                    description="Joint rate of the rear hip pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="dq_rear_knee" valueReference="30" causality="input" variability="continuous"
                    description="Joint rate of the rear knee pair (plant output)">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="contact_front" valueReference="31" causality="input" variability="discrete"
                    description="Front feet touch the terrain (plant output)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="contact_rear" valueReference="32" causality="input" variability="discrete"
                    description="Rear feet touch the terrain (plant output)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="gait_kind" valueReference="33" causality="input" variability="discrete"
                    description="Gait being played: 1 start, 2 periodic, 3 stop (tracker output)">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="jump_distance" valueReference="34" causality="input" variability="continuous"
                    description="Distance D of the interpolated gait (3a)-(3b) (tracker output)">
      <Real unit="m" start="0.7"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="gait_time" valueReference="35" causality="input" variability="continuous"
                    description="Time in the gait, 0 at its first knot (tracker output)">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="gait_origin_x" valueReference="36" causality="input" variability="continuous"
                    description="World x of the gait frame origin (front contact point at the gait start) (tracker output)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="gait_origin_z" valueReference="37" causality="input" variability="continuous"
                    description="World z of the gait frame origin (the stone top as measured) (tracker output)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="gait_hold" valueReference="38" causality="input" variability="discrete"
                    description="The gait reference is frozen at gait_time (standing, waiting for a touchdown) (tracker output)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="gait_seq" valueReference="39" causality="input" variability="discrete"
                    description="Schedule event counter: changes at every gait change and touchdown (tracker output)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="f_front_x" valueReference="40" causality="output" variability="discrete" initial="calculated"
                    description="f*_MPC: ground reaction force on the front foot pair, world x, first stage of the QP solution (or the reference on fallback; 0 off contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="f_front_z" valueReference="41" causality="output" variability="discrete" initial="calculated"
                    description="f*_MPC: ground reaction force on the front foot pair, world z, first stage of the QP solution (or the reference on fallback; 0 off contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="f_rear_x" valueReference="42" causality="output" variability="discrete" initial="calculated"
                    description="f*_MPC: ground reaction force on the rear foot pair, world x, first stage of the QP solution (or the reference on fallback; 0 off contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="f_rear_z" valueReference="43" causality="output" variability="discrete" initial="calculated"
                    description="f*_MPC: ground reaction force on the rear foot pair, world z, first stage of the QP solution (or the reference on fallback; 0 off contact)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="f_ref_front_x" valueReference="44" causality="output" variability="discrete" initial="calculated"
                    description="f_d used by the MPC for its first stage (front foot pair, world x); the tracker applies f_front_x - f_ref_front_x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="f_ref_front_z" valueReference="45" causality="output" variability="discrete" initial="calculated"
                    description="f_d used by the MPC for its first stage (front foot pair, world z); the tracker applies f_front_z - f_ref_front_z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="f_ref_rear_x" valueReference="46" causality="output" variability="discrete" initial="calculated"
                    description="f_d used by the MPC for its first stage (rear foot pair, world x); the tracker applies f_rear_x - f_ref_rear_x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="f_ref_rear_z" valueReference="47" causality="output" variability="discrete" initial="calculated"
                    description="f_d used by the MPC for its first stage (rear foot pair, world z); the tracker applies f_rear_z - f_ref_rear_z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="qp_status" valueReference="48" causality="output" variability="discrete" initial="calculated"
                    description="0 solved, 1 almost solved; fallback: -1 infeasible, -2 unbounded, -3 iteration limit, -4 time budget, -5 numerical error, -6 non-finite solution, -7 invalid gait command">
      <Integer/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="qp_iterations" valueReference="49" causality="output" variability="discrete" initial="calculated"
                    description="Interior-point iterations of the last solve">
      <Integer/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="solve_time_ms" valueReference="50" causality="output" variability="discrete" initial="calculated"
                    description="Wall time of the last QP solve (a measurement, not deterministic)">
      <Real unit="ms"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="fallback" valueReference="51" causality="output" variability="discrete" initial="calculated"
                    description="The forces are the reference (the QP failed or the command was invalid)">
      <Boolean/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="mpc_seq" valueReference="52" causality="output" variability="discrete" initial="calculated"
                    description="gait_seq of the last solve">
      <Integer/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="solve_count" valueReference="53" causality="output" variability="discrete" initial="calculated"
                    description="Number of solves so far">
      <Integer/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="sample_time" valueReference="54" causality="output" variability="discrete" initial="calculated"
                    description="Communication point of the last solve">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="start_sigma_pitch_rate" valueReference="55" causality="parameter" variability="fixed"
                    description="Bryson weight of the pitch rate while the start gait plays (it takes off from the standing pose, whose pitch error it must remove; the periodic and stop gaits use sigma_pitch_rate)">
      <Real unit="rad/s" start="0.5" min="1e-6"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="friction_mu_low" valueReference="56" causality="parameter" variability="fixed"
                    description="Friction coefficient of the cone (7c) while a gait of the low-friction library plays (gait_low_friction), what that library was planned for; never wider than friction_mu">
      <Real start="0.5" min="1e-6"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="gait_low_friction" valueReference="57" causality="input" variability="discrete"
                    description="The gait comes from the low-friction library in resources/low_friction/ (tracker output; false: the main library)">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <!-- The forces are computed at a sample instant from the inputs of that instant (direct
           feedthrough) and held between samples. -->
      <Unknown index="41" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="42" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="43" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="44" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="45" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="46" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="47" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="48" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="49" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="50" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="51" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="52" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="53" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="54" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="55" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
    </Outputs>
    <InitialUnknowns>
      <!-- At initialization the outputs depend on the same inputs (and on the parameters). -->
      <Unknown index="41" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="42" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="43" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="44" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="45" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="46" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="47" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="48" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="49" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="50" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="51" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="52" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="53" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="54" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
      <Unknown index="55" dependencies="18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
