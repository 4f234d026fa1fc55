<!-- expect: models/detached_loop.urdf line 7: joint 'ab' is not connected to the root link 'base': the joints above it form a loop -->
<SpacetimeTool name="model_urdf_detached_loop">
    <model_file>models/detached_loop.urdf</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>10</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <constraints>
        <PoseAtTime name="start">
            <time>start</time>
            <coordinates>q</coordinates>
            <values>0</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
