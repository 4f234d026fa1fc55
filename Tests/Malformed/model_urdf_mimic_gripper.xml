<!-- expect: models/mimic_gripper.urdf line 18: <mimic> in joint 'right_finger' (line 18) -->
<SpacetimeTool name="model_urdf_mimic_gripper">
    <model_file>models/mimic_gripper.urdf</model_file>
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
            <coordinates>left_finger</coordinates>
            <values>0</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
