<!-- expect: line 19: a list of 4 values, above the limit of 3 values (raise it with --limit list-length=N) -->
<!-- args: --limit list-length=3 -->
<SpacetimeTool name="too_many_list_values">
    <model_file>../../Models/particle.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <PiecewiseLinear name="mesh">
            <num_intervals>10</num_intervals>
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
            <speeds>0 0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="end_at_b">
            <time>end</time>
            <coordinates>tx ty</coordinates>
            <values>1 0</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
