<?xml version="1.0" encoding="UTF-8"?>
<!-- Double pendulum swing-up: two 1 kg point masses on massless 1 m links (Models/double_pendulum.osim),
     from hanging q = (-pi/2, 0) to upright q = (pi/2, 0) in 1 s, at rest at both ends, minimizing
     the integral of tau_1^2 + tau_2^2, with |tau| <= 200. Converged continuous optimum: 542.50.
     (Without the torque bounds Ipopt reaches another local optimum, 589.1, from the same guess.) -->
<SpacetimeTool name="double_pendulum_swingup">
    <model_file>../Models/double_pendulum.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <!-- A cubic B-spline on 50 knot spans, two Gauss points per span (the fewest that
             integrate the squared accelerations exactly). -->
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
            <coordinates>q1 q2</coordinates>
            <values>-1.5707963267948966 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="upright_at_rest">
            <time>end</time>
            <coordinates>q1 q2</coordinates>
            <values>1.5707963267948966 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <GeneralizedForceBounds name="torque_limits">
            <coordinates>q1 q2</coordinates>
            <lower>-200 -200</lower>
            <upper>200 200</upper>
        </GeneralizedForceBounds>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
