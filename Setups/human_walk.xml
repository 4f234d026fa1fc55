<?xml version="1.0" encoding="UTF-8"?>
<!-- One gait cycle of the planar human (Models/human2d.osim, 75 kg, 1.75 m, torque-driven) at an
     average speed of 1.3 m/s: a stride of 1.43 m in 1.1 s (about 109 steps a minute), from right
     heel strike to the next. The state at the end is the state at the start, the torso 1.43 m
     further on. No symmetry between the legs is imposed.
     Contact schedule (each foot rolls heel, flat foot, toe; % of the cycle): right heel 0-6,
     right heel and toe 6-40, right toe 40-62 (toe-off); left toe until 12, left heel strike at 50,
     left heel 50-56, heel and toe 56-90, toe 90-100. Stance 62% of the cycle. The phase times are
     given, not predicted. Where the feet land is the optimizer's choice (no slip while down,
     friction 0.8); out of contact they stay above the ground.
     The soles are compliant in one respect: each marker's force rises from zero where it lands,
     falls to zero where it lifts off, never jumps (also where the foot rolls from heel to flat
     foot to toe), and changes by at most 10 body weights per second (7360 N/s), about the loading
     rate measured in walking (8 BW/s at 1.5 m/s, Keller et al. 1996, Clin. Biomech. 11(5)).
     The ground forces repeat over the cycle too (Periodicity's contact_forces), so the right
     heel's force starts from zero at its heel strike, as it ends.
     Without them, rigid contact lets the load land on the flat foot at once, in force spikes no
     person's walk shows (Tests/Benchmarks/RESULTS.md).
     Objective: the normalized effort, the integral of sum_j (tau_j / tau_max,j)^2, tau_max the
     model's peak isometric torques (Anderson et al. 2007), within those limits and the joint
     ranges. Error control: MeshRefinement's defaults. -->
<SpacetimeTool name="human_walk">
    <num_threads>2</num_threads>
    <model_file>../Models/human2d.osim</model_file>
    <time_range>0 1.1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>50</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="normalized_effort">
            <normalize_by_limits>true</normalize_by_limits>
        </Effort>
    </objectives>
    <constraints>
        <!-- Where the cycle starts: otherwise the same walk shifted along the ground would be
             another solution (the feet land where the optimizer chooses). -->
        <PoseAtTime name="start_at_the_origin">
            <time>start</time>
            <coordinates>pelvis_tx</coordinates>
            <values>0</values>
        </PoseAtTime>
        <!-- The left toe is down at both ends, so its contact already makes pelvis_ty and the
             torso's speeds periodic: listing them too would repeat constraints. -->
        <Periodicity name="one_stride">
            <coordinates>pelvis_tilt pelvis_tx hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <value_offsets>0 1.43 0 0 0 0 0 0</value_offsets>
            <contact_forces>true</contact_forces>
        </Periodicity>
        <Periodicity name="one_stride_speeds">
            <coordinates>pelvis_tilt hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <values>false</values>
            <speeds>true</speeds>
        </Periodicity>
        <ContactPhase name="right_heel_strike">
            <markers>heel_r</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0 0.066</time_interval>
        </ContactPhase>
        <ContactPhase name="right_foot_flat">
            <markers>heel_r toe_r</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0.066 0.44</time_interval>
        </ContactPhase>
        <ContactPhase name="right_push_off">
            <markers>toe_r</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0.44 0.682</time_interval>
        </ContactPhase>
        <ContactPhase name="left_push_off">
            <markers>toe_l</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0 0.132</time_interval>
        </ContactPhase>
        <ContactPhase name="left_heel_strike">
            <markers>heel_l</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0.55 0.616</time_interval>
        </ContactPhase>
        <ContactPhase name="left_foot_flat">
            <markers>heel_l toe_l</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0.616 0.99</time_interval>
        </ContactPhase>
        <ContactPhase name="left_toe_at_the_end">
            <markers>toe_l</markers>
            <zero_force_at_transitions>true</zero_force_at_transitions>
            <continuous_force>true</continuous_force>
            <max_force_rate>7360</max_force_rate>
            <time_interval>0.99 1.1</time_interval>
        </ContactPhase>
        <NonPenetration name="right_heel_above_ground">
            <markers>heel_r</markers>
            <except_intervals>0 0.44</except_intervals>
        </NonPenetration>
        <NonPenetration name="right_toe_above_ground">
            <markers>toe_r</markers>
            <except_intervals>0.066 0.682</except_intervals>
        </NonPenetration>
        <NonPenetration name="left_heel_above_ground">
            <markers>heel_l</markers>
            <except_intervals>0.55 0.99</except_intervals>
        </NonPenetration>
        <NonPenetration name="left_toe_above_ground">
            <markers>toe_l</markers>
            <except_intervals>0 0.132 0.616 1.1</except_intervals>
        </NonPenetration>
        <GeneralizedForceBounds name="torque_limits"/>
    </constraints>
    <mesh_refinement>
        <MeshRefinement name="error_control"/>
    </mesh_refinement>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
