<?xml version="1.0" encoding="UTF-8"?>
<!-- Reach with the 7-link Panda arm (Models/panda_arm.urdf: Franka Emika's kinematics and limits,
     the identified link inertias of Gaz et al. 2019), under gravity: from its "ready" pose at rest,
     tool center point at (0.307, 0, 0.487) m, to (0.4, 0.3, 0.3) m with the gripper pointing
     straight down (panda_link8 0.1034 m above the tool center point), at rest, in 1 s.
     Objective: effort normalized by each joint's torque limit (weights (87 / limit)^2: 1 for
     joints 1-4, 52.5625 for the 12 N m wrist joints; without them the optimum swings the light
     wrist through its whole range) plus a jerk term weighted to a few tenths of a percent of the
     objective: the redundant arm's effort is nearly flat along some motions, and without the
     term Ipopt's Hessian regularization climbs to 1e11 at the optimum and the solve takes twice
     the iterations (Tests/Benchmarks/RESULTS.md). Joint ranges (CoordinateBounds) and torque
     limits (GeneralizedForceBounds), both the URDF's, hold at every evaluation point.
     The open-loop arm under gravity is unstable: the forward-dynamics replay restarts from the
     solution's state wherever it has doubled a small deviation (the verifier's default). -->
<SpacetimeTool name="panda_reach">
    <model_file>../Models/panda_arm.urdf</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>30</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort">
            <coordinate_weights>1 1 1 1 52.5625 52.5625 52.5625</coordinate_weights>
        </Effort>
        <SmoothnessRegularizer name="smooth">
            <weight>1e-7</weight>
            <quantity>jerk</quantity>
        </SmoothnessRegularizer>
    </objectives>
    <constraints>
        <PoseAtTime name="ready_at_rest">
            <time>start</time>
            <coordinates>panda_joint1 panda_joint2 panda_joint3 panda_joint4 panda_joint5 panda_joint6 panda_joint7</coordinates>
            <values>0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483</values>
            <speeds>0 0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="at_rest_at_the_end">
            <time>end</time>
            <coordinates>panda_joint1 panda_joint2 panda_joint3 panda_joint4 panda_joint5 panda_joint6 panda_joint7</coordinates>
            <speeds>0 0 0 0 0 0 0</speeds>
        </PoseAtTime>
        <MarkerAtTime name="reach">
            <marker>panda_hand_tcp</marker>
            <time>end</time>
            <position>0.4 0.3 0.3</position>
        </MarkerAtTime>
        <MarkerAtTime name="gripper_down">
            <marker>panda_link8</marker>
            <time>end</time>
            <position>0.4 0.3 0.4034</position>
        </MarkerAtTime>
        <CoordinateBounds name="joint_ranges"/>
        <GeneralizedForceBounds name="torque_limits"/>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
    <verifier>
        <ForwardDynamicsVerifier name="replay">
        </ForwardDynamicsVerifier>
    </verifier>
</SpacetimeTool>
