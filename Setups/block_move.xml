<?xml version="1.0" encoding="UTF-8"?>
<!-- The block move: a 1 kg block on a frictionless slider (Models/block.osim) pushed by F from
     x = 0 to x = 1 m in 1 s, at rest at both ends, on the least effort, integral of F^2 dt.
     Analytic optimum: x = 3 t^2 - 2 t^3, F = 6 - 12 t, objective 12. Hermite-Simpson collocation
     represents that cubic exactly, so every mesh gives 12 (to the solver's tolerance); change
     the parameterization to CubicBezier, BSpline or TrapezoidalCollocation to compare. -->
<SpacetimeTool name="block_move">
    <model_file>../Models/block.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>20</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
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
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
