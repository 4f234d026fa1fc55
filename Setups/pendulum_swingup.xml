<?xml version="1.0" encoding="UTF-8"?>
<!-- Pendulum swing-up: a 1 kg point mass on a massless 1 m link (Models/pendulum.osim, gravity
     9.81), driven by the torque tau at the pin, from hanging q = -pi/2 at rest to upright
     q = pi/2 at rest in 1 s, minimizing the integral of tau^2 dt, with |tau| <= 100 N m.
     Inverse dynamics: tau = m l^2 q'' + m g l cos(q). The bound is not active at the optimum
     (the largest |tau| is 18.5 N m); it is there to keep the solver among physical torques.
     Continuous optimum 148.123318 (Euler-Lagrange equations solved by shooting); on this mesh
     148.123323. Tests/Setups/PendulumSwingupTest.cpp checks both, and a fine BSpline solve. -->
<SpacetimeTool name="pendulum_swingup">
    <model_file>../Models/pendulum.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>50</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <constraints>
        <PoseAtTime name="hanging_at_rest">
            <time>start</time>
            <coordinates>q</coordinates>
            <values>-1.5707963267948966</values>
            <speeds>0</speeds>
        </PoseAtTime>
        <PoseAtTime name="upright_at_rest">
            <time>end</time>
            <coordinates>q</coordinates>
            <values>1.5707963267948966</values>
            <speeds>0</speeds>
        </PoseAtTime>
        <GeneralizedForceBounds name="torque_limit">
            <coordinates>q</coordinates>
            <lower>-100</lower>
            <upper>100</upper>
        </GeneralizedForceBounds>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
