<?xml version="1.0" encoding="UTF-8"?>
<!-- Two Luxo jumps in a row (Setups/luxo_jump.xml explains every element): five phases, stance
     [0, 0.4] s, flight [0.4, 0.8], stance [0.8, 1.2], flight [1.2, 1.6], stance [1.6, 2.0], each
     jump 0.4 m forward (the base at x = 0, 0.4 and 0.8 m); in the middle stance the lamp lands and
     takes off again without coming to rest. The mesh spacing is the single jump's.
     Verification as in luxo_jump. -->
<SpacetimeTool name="luxo_double_hop">
    <num_threads>2</num_threads>
    <model_file>../Models/luxo.osim</model_file>
    <time_range>0 2.0</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>100</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <JointSpringEffort name="spring_effort">
            <coordinates>q_lower q_upper q_head</coordinates>
            <stiffness>1 1 1</stiffness>
            <rest_values>1.0 1.6 -2.6</rest_values>
        </JointSpringEffort>
        <SmoothnessRegularizer name="smoothness">
            <quantity>jerk</quantity>
            <weight>1e-8</weight>
        </SmoothnessRegularizer>
    </objectives>
    <constraints>
        <PoseAtTime name="crouched_at_rest">
            <time>start</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="landed_crouched_at_rest">
            <time>end</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <ContactPhase name="takeoff">
            <markers>heel toe</markers>
            <time_interval>0 0.4</time_interval>
            <ground_points>-0.1 0 0.1 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <ContactPhase name="middle">
            <markers>heel toe</markers>
            <time_interval>0.8 1.2</time_interval>
            <ground_points>0.3 0 0.5 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <ContactPhase name="landing">
            <markers>heel toe</markers>
            <time_interval>1.6 2.0</time_interval>
            <ground_points>0.7 0 0.9 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <NonPenetration name="feet_above_ground">
            <markers>heel toe</markers>
            <except_intervals>0 0.4 0.8 1.2 1.6 2.0</except_intervals>
        </NonPenetration>
        <!-- The head keeps 3 mm off the ground at the evaluation points: the optimum bends it
             down to skim the floor, and without the margin it dips into the ground between them. -->
        <NonPenetration name="head_above_ground">
            <markers>head</markers>
            <clearance>0.003</clearance>
        </NonPenetration>
    </constraints>
    <mesh_refinement>
        <!-- Its default tolerances: the law's residual between the points at most 0.1% of the weight, the kinematic defect 1%. -->
        <MeshRefinement name="error_control"/>
    </mesh_refinement>
    <solver>
        <IpoptSolver name="ipopt">
            <max_iterations>500</max_iterations>
        </IpoptSolver>
    </solver>
</SpacetimeTool>
