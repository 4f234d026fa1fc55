<!-- expect: line 31: makes more than 2e6 grid points over 1 s; expected at least 5e-07 -->
<SpacetimeTool name="verifier_tiny_output_step">
    <model_file>../../Models/particle.osim</model_file>
    <time_range>0 1</time_range>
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
        <IpoptSolver name="ipopt"/>
    </solver>
    <verifier>
        <ForwardDynamicsVerifier name="replay">
            <output_step>1e-9</output_step>
        </ForwardDynamicsVerifier>
    </verifier>
</SpacetimeTool>
