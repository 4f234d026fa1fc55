<!-- expect: models/misspelt_inertial.urdf line 6: <intertial> in link 'bob' (did you mean 'inertial'?) -->
<SpacetimeTool name="model_urdf_misspelt_inertial">
    <model_file>models/misspelt_inertial.urdf</model_file>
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
