<!-- expect: line 7: 1000000000 intervals, above the limit of 20000 intervals (raise it with --limit intervals=N) -->
<SpacetimeTool name="too_many_intervals">
    <model_file>../../Models/particle.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>1000000000</num_intervals>
        </HermiteSimpsonCollocation>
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
