<?xml version="1.0" encoding="UTF-8"?>
<!-- The double pendulum swing-up of double_pendulum_swingup.xml, transcribed by Hermite-Simpson
     collocation on 50 intervals. From the generated guess Ipopt reaches the local optimum 589.10,
     not the 542.50 the B-spline setup reaches: the multi-start study
     double_pendulum_multistart.xml (beside it) finds both and counts the starts that reach each. -->
<SpacetimeTool name="double_pendulum_hermite_simpson">
    <model_file>../../Models/double_pendulum.osim</model_file>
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
