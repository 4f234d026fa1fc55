<!-- expect: line 5: expected mesh sizes below the parameterization's own (20), got 40 -->
<SpacetimeTool name="mesh_continuation_too_fine">
    <model_file>../../Models/particle.osim</model_file>
    <time_range>0 1</time_range>
    <mesh_continuation>10 40</mesh_continuation>
    <parameterization>
        <PiecewiseLinear name="mesh">
            <num_intervals>20</num_intervals>
        </PiecewiseLinear>
    </parameterization>
    <objectives>
        <Effort name="fuel"/>
    </objectives>
    <constraints>
        <PoseAtTime name="start_at_a_at_rest">
            <time>start</time>
            <coordinates>tx ty</coordinates>
            <values>0 0</values>
            <speeds>0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="end_at_b">
            <time>end</time>
            <coordinates>tx ty</coordinates>
            <values>1 0</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
