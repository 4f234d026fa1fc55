<?xml version="1.0" encoding="UTF-8"?>
<!-- Standing up from a low seat with the planar human (Models/human2d.osim, 75 kg, 1.75 m,
     torque-driven), from the moment the seat no longer carries any weight (seat-off): at rest,
     knees bent 90 degrees, both feet flat at their standing points; then up, in 1.5 s, to
     standing upright at rest (hips, knees and ankles straight). The optimizer chooses how far the
     trunk leans forward at seat-off and how the joints share the rise, within the model's joint
     ranges and torque limits (Anderson et al. 2007's peak isometric torques).
     Objective: the normalized effort, the integral of sum_j (tau_j / tau_max,j)^2.
     Contact: heel and toe of each foot on the ground at their standing points throughout
     (friction 0.8). Error control: MeshRefinement's defaults. -->
<SpacetimeTool name="human_sit_to_stand">
    <model_file>../Models/human2d.osim</model_file>
    <time_range>0 1.5</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>40</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="normalized_effort">
            <normalize_by_limits>true</normalize_by_limits>
        </Effort>
    </objectives>
    <constraints>
        <PoseAtTime name="knees_bent_90_degrees_at_seat_off">
            <time>start</time>
            <coordinates>knee_angle_r knee_angle_l</coordinates>
            <values>-1.5707963267948966 -1.5707963267948966</values>
        </PoseAtTime>
        <PoseAtTime name="at_rest_at_seat_off">
            <time>start</time>
            <coordinates>hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <speeds>0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <!-- The feet stay flat at their points, so these fix the torso too: standing upright. -->
        <PoseAtTime name="standing_upright_at_rest">
            <time>end</time>
            <coordinates>hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <values>0 0 0 0 0 0</values>
            <speeds>0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <ContactPhase name="feet_on_the_ground">
            <markers>heel_r toe_r heel_l toe_l</markers>
            <time_interval>0 1.5</time_interval>
            <ground_points>-0.0648586 0 0.121934 0 -0.0648586 0 0.121934 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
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
