<?xml version="1.0" encoding="UTF-8"?>
<!-- The double pendulum swing-up of double_pendulum_swingup.xml on the URDF model
     (Models/double_pendulum.urdf, the same physics: two 1 kg point masses on massless 1 m links,
     gravity 9.81): from hanging (-pi/2, 0) to upright (pi/2, 0) in 1 s, at rest at both ends,
     minimizing the integral of tau_1^2 + tau_2^2. The torque bounds are the URDF's effort limits
     (200 N m; GeneralizedForceBounds takes them from the actuators by default). Same mesh and
     solver as the .osim setup, so the same optimum: 542.50
     (Tests/Setups/UrdfSetupsTest.cpp checks it). The coordinates are named after the URDF joints. -->
<SpacetimeTool name="double_pendulum_urdf_swingup">
    <model_file>../Models/double_pendulum.urdf</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <BSpline name="mesh">
            <degree>3</degree>
            <num_control_points>53</num_control_points>
            <points_per_span>2</points_per_span>
        </BSpline>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <constraints>
        <PoseAtTime name="hanging_at_rest">
            <time>start</time>
            <coordinates>shoulder elbow</coordinates>
            <values>-1.5707963267948966 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="upright_at_rest">
            <time>end</time>
            <coordinates>shoulder elbow</coordinates>
            <values>1.5707963267948966 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <GeneralizedForceBounds name="effort_limits"/>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
