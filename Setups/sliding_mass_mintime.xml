<?xml version="1.0" encoding="UTF-8"?>
<!-- Minimum time: the sliding mass (Models/sliding_mass.osim: 2 kg, no gravity, coordinate x,
     actuator F) from x = 0 to x = 1 m, at rest at both ends, with |F| <= 50 N, in the least time.
     The final time is free in [0.1, 2] s (the 1 s of time_range is the guess).
     Continuous optimum: bang-bang, a = F / m = 25 m/s^2 for half the way and -25 for the other
     half, tf = 2 sqrt(1 m / 25 m/s^2) = 0.4 s. On 15 intervals the switch falls inside an
     interval, which the solve rounds off (tf 0.40030 s); the mesh refinement finds that interval
     by the force bound's activity changing inside it and halves it until tf stops moving. -->
<SpacetimeTool name="sliding_mass_mintime">
    <model_file>../Models/sliding_mass.osim</model_file>
    <time_range>0 1</time_range>
    <final_time_bounds>0.1 2</final_time_bounds>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>15</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <FinalTime name="time"/>
    </objectives>
    <constraints>
        <PoseAtTime name="start_at_rest">
            <time>start</time>
            <coordinates>x</coordinates>
            <values>0</values>
            <speeds>0</speeds>
        </PoseAtTime>
        <PoseAtTime name="end_at_rest">
            <time>end</time>
            <coordinates>x</coordinates>
            <values>1</values>
            <speeds>0</speeds>
        </PoseAtTime>
        <GeneralizedForceBounds name="force_limit">
            <coordinates>x</coordinates>
            <lower>-50</lower>
            <upper>50</upper>
        </GeneralizedForceBounds>
    </constraints>
    <mesh_refinement>
        <MeshRefinement name="error_control"/>
    </mesh_refinement>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
