<?xml version="1.0" encoding="UTF-8"?>
<!-- WORK IN PROGRESS (issue 4): from the generated guess Ipopt reaches Solved_To_Acceptable_Level
     in about 235 iterations (objective 4.656), not yet Solve_Succeeded; kept out of Setups/ so
     that the every-setup tests (derivative check, verification) stay about setups that work.
     The jumping Luxo lamp (Witkin & Kass 1988, section 5): from rest in a crouch with its base at
     x = 0, jump 0.4 m forward, land, and come to rest. Contact schedule: heel and toe on the
     ground on [0, 0.4] s, flight on [0.4, 0.8] s, heel and toe on the ground again on [0.8, 1.2] s
     at points 0.4 m ahead. The base is unactuated (UnactuatedDynamics: it moves only by the
     contact forces and gravity); the three joints are actuated.
     Objective: the seed's metric, the torque the joint springs do not supply,
     integral of sum_j (tau_j + k (q_j - q_rest,j))^2, with k = 1 N m/rad and the rest angles of
     the crouch (Models/luxo.osim's default pose: q_lower 1.0, q_upper 1.6, q_head -2.6 rad).
     Friction mu = 0.8. The initial guess is generated: the poses below interpolated in time. -->
<SpacetimeTool name="luxo_jump">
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
    </objectives>
    <constraints>
        <UnactuatedDynamics name="physics"/>
        <PoseAtTime name="crouched_at_rest">
            <time>start</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="base_at_rest">
            <time>start</time>
            <coordinates>base_rz base_tx base_ty</coordinates>
            <values>0 0 0</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="landed_crouched_at_rest">
            <time>end</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="base_landed_at_rest">
            <time>end</time>
            <coordinates>base_rz base_tx base_ty</coordinates>
            <values>0 0.4 0</values>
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
        <NonPenetration name="above_ground">
            <markers>heel toe head</markers>
            <except_intervals>0 0.4 0.8 1.2</except_intervals>
        </NonPenetration>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
            <max_iterations>500</max_iterations>
            <hessian_approximation>exact</hessian_approximation>
        </IpoptSolver>
    </solver>
</SpacetimeTool>
