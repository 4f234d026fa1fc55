<?xml version="1.0" encoding="UTF-8"?>
<!-- A squat jump with the planar human (Models/human2d.osim, 75 kg, 1.75 m, torque-driven): from
     rest in a squat, knees bent 90 degrees, both feet flat at x = 0, push off, leave the ground at
     0.35 s, and reach the apex at 0.6 s at rest (every speed zero: no forward drift, no spin).
     The flight time fixes the height: the mass centre leaves the ground at g (0.25 s) = 2.45 m/s
     and rises (g / 2) (0.25 s)^2 = 0.307 m. The optimizer chooses the squat's hip and ankle
     angles, the push and the landing-ready pose, within the model's joint ranges and torque
     limits (Anderson et al. 2007's peak isometric torques).
     Objective: the normalized effort, the integral of sum_j (tau_j / tau_max,j)^2.
     Contact: heel and toe of each foot on the ground at their standing points during the push
     (friction 0.8), above it in flight. The takeoff is a phase boundary of the mesh, where the
     force may drop to zero at once, as rigid contact allows (the optimum pushes hardest just
     before it). Error control: MeshRefinement's defaults. -->
<SpacetimeTool name="human_squat_jump">
    <model_file>../Models/human2d.osim</model_file>
    <time_range>0 0.6</time_range>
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
        <PoseAtTime name="knees_bent_90_degrees">
            <time>start</time>
            <coordinates>knee_angle_r knee_angle_l</coordinates>
            <values>-1.5707963267948966 -1.5707963267948966</values>
        </PoseAtTime>
        <PoseAtTime name="at_rest_in_the_squat">
            <time>start</time>
            <coordinates>hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <speeds>0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="at_rest_at_the_apex">
            <time>end</time>
            <coordinates>pelvis_tilt pelvis_tx pelvis_ty hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l</coordinates>
            <speeds>0 0 0 0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <ContactPhase name="push_off">
            <markers>heel_r toe_r heel_l toe_l</markers>
            <time_interval>0 0.35</time_interval>
            <ground_points>-0.0648586 0 0.121934 0 -0.0648586 0 0.121934 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <NonPenetration name="feet_above_ground">
            <markers>heel_r toe_r heel_l toe_l</markers>
            <except_intervals>0 0.35</except_intervals>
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
