<?xml version="1.0" encoding="UTF-8"?>
<!-- Cart-pole swing-up, an underactuated task: the cart (1 kg, Models/cartpole.osim) is pushed
     along its rail by the force at its slider; the pole (a 0.5 kg point mass on a 0.5 m rod) has
     no actuator, so only the cart's motion can raise it (the physical law, on in every setup:
     the hinge feels no generalized force). From hanging at rest with the cart at x = 0 to the
     pole balanced upright at rest with the cart back at x = 0, in 2 s, minimizing the integral
     of force^2 dt, with |force| <= 20 N and the cart within 1 m of the start.
     Verification at the verifier's defaults: the replay of a pole balanced upright on an
     open-loop force diverges from any error (an inverted pendulum), which the verifier's
     automatic windows follow. -->
<SpacetimeTool name="cartpole_swingup">
    <model_file>../Models/cartpole.osim</model_file>
    <time_range>0 2</time_range>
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
            <coordinates>x theta</coordinates>
            <values>0 -1.5707963267948966</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="balanced_at_rest">
            <time>end</time>
            <coordinates>x theta</coordinates>
            <values>0 1.5707963267948966</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <GeneralizedForceBounds name="force_limit">
            <coordinates>x</coordinates>
            <lower>-20</lower>
            <upper>20</upper>
        </GeneralizedForceBounds>
        <CoordinateBounds name="rail">
            <coordinates>x</coordinates>
            <lower>-1</lower>
            <upper>1</upper>
        </CoordinateBounds>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
