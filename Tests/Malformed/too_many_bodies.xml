<!-- expect: models/bad_mass.osim line 14: body 2 is above the limit of 1 bodies (raise it with --limit bodies=N) -->
<!-- args: --limit bodies=1 -->
<SpacetimeTool name="too_many_bodies">
    <model_file>models/bad_mass.osim</model_file>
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
            <speeds>0 0</speeds>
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
