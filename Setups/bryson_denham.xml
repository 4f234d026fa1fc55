<?xml version="1.0" encoding="UTF-8"?>
<!-- Bryson-Denham: a state constraint with a touching arc (Bryson, Denham and Dreyfus 1963,
     "Optimal programming problems with inequality constraints I", AIAA J. 1(11); Bryson and Ho
     1975, "Applied Optimal Control", sec. 3.11). The 1 kg block of Models/block.osim leaves
     x = 0 at 1 m/s, must not pass the wall at x = l = 1/9 m, and is back at x = 0 moving at
     -1 m/s at t = 1 s, on the least integral of F^2 dt.
     Analytic optimum for l <= 1/6: F = -2/(3l) (1 - t/(3l)) on [0, 3l], zero on the arc
     [3l, 1 - 3l] where the block rests against the wall, and the mirror image after it; the
     objective is 8/(9l) = 8. The arc's junctions at 1/3 and 2/3 s, where dF/dt jumps, are never
     knots of the mesh's halvings, so only refinement gets the objective right: the intervals
     cluster there (Tests/Setups/BrysonDenhamTest.cpp). On the given 16 intervals alone the
     objective is 7.99968, below the optimum: the wall holds only at the points; refined, 8 to 1e-7. -->
<SpacetimeTool name="bryson_denham">
    <model_file>../Models/block.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>16</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <constraints>
        <PoseAtTime name="leaves">
            <time>start</time>
            <coordinates>x</coordinates>
            <values>0</values>
            <speeds>1</speeds>
        </PoseAtTime>
        <PoseAtTime name="returns">
            <time>end</time>
            <coordinates>x</coordinates>
            <values>0</values>
            <speeds>-1</speeds>
        </PoseAtTime>
        <CoordinateBounds name="wall">
            <coordinates>x</coordinates>
            <lower>-10</lower>
            <upper>0.111111111111111</upper>
        </CoordinateBounds>
    </constraints>
    <mesh_refinement>
        <!-- The analytic comparison asks for a part in a million: a kinematic defect 100 times
             tighter than the default 1% (the residual has nothing to measure: every coordinate
             is actuated). -->
        <MeshRefinement name="error_control">
            <defect_tolerance>1e-4</defect_tolerance>
        </MeshRefinement>
    </mesh_refinement>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
