<?xml version="1.0" encoding="UTF-8"?>
<!-- The jumping Luxo lamp (Witkin & Kass 1988, section 5): from rest in a crouch with its base
     at x = 0, jump 0.4 m forward, land, and come to rest.
     Contact: heel and toe on the ground on [0, 0.4] s at x = -0.1 and 0.1, flight on [0.4, 0.8] s,
     on the ground again on [0.8, 1.2] s at x = 0.3 and 0.5. The contact phases place the floating
     base (so no pose constraint on it) and give its generated guess, a bump as high as a
     free-fall arc's in flight. The base is unactuated (the physical law, on in every setup: only the contact forces
     and gravity move it); the three joints are actuated. Friction mu = 0.8. Takeoff and touchdown are phase
     boundaries of the mesh, where the accelerations and the contact forces may jump, as rigid
     contact allows.
     Objective: the torque the joint springs do not supply, integral of
     sum_j (tau_j + k (q_j - q_rest,j))^2 with k = 1 N m/rad and the crouch as rest pose, plus a
     small jerk regularizer, without which the optimum lets Hermite-Simpson's accelerations
     alternate between nodes and midpoints, a motion that obeys the law only at the points.
     Error control: after the solve on 60 intervals, the intervals where the law's residual between
     the points exceeds 0.1% of the lamp's weight are halved and the problem solved again from the
     previous solution, until none does (MeshRefinement's defaults).
     Verification at the verifier's defaults: the verdict rests on the backward error; the
     open-loop replay of a stance on prescribed forces is unstable (a light base under a tall arm),
     so the verifier restarts it from the solution's state wherever the motion has doubled a small
     deviation (its max_amplification default). The hinges stay within luxo.osim's ranges, which
     it clamps (the tool's coordinate_ranges). -->
<SpacetimeTool name="luxo_jump">
    <num_threads>2</num_threads>
    <model_file>../Models/luxo.osim</model_file>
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
