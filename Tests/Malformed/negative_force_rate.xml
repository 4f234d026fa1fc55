<!-- expect: line 39: expected a rate in N/s -->
<SpacetimeTool name="negative_force_rate">
    <num_threads>2</num_threads>
    <model_file>../../Models/luxo.osim</model_file>
    <time_range>0 1.2</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>60</num_intervals>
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
            <max_force_rate>-100</max_force_rate>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <ContactPhase name="landing">
            <markers>heel toe</markers>
            <time_interval>0.8 1.2</time_interval>
            <ground_points>0.3 0 0.5 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
        </ContactPhase>
        <NonPenetration name="feet_above_ground">
            <markers>heel toe</markers>
            <except_intervals>0 0.4 0.8 1.2</except_intervals>
        </NonPenetration>
        <NonPenetration name="head_above_ground">
            <markers>head</markers>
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
