<?xml version="1.0" encoding="UTF-8"?>
<!-- Setups/particle_A.xml plus the example plugin's SquaredAcceleration objective. The install
     test copies it into the installed share/spacetime/Setups, so model_file resolves to the
     installed model; run it with the out-of-tree plugin:
       spacetime-tool --library libspacetime_example_plugin.so particle_A_smooth.xml -->
<SpacetimeTool name="particle_A_smooth">
    <model_file>../Models/particle.osim</model_file>
    <time_range>0 1</time_range>
    <parameterization>
        <PiecewiseLinear name="mesh">
            <num_intervals>20</num_intervals>
        </PiecewiseLinear>
    </parameterization>
    <objectives>
        <Effort name="fuel"/>
        <SquaredAcceleration name="smooth">
            <scale>0.001</scale>
        </SquaredAcceleration>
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
    <!-- PiecewiseLinear replays to O(h): the tolerance of Setups/particle_A.xml, which explains it. -->
    <verifier>
        <ForwardDynamicsVerifier name="replay">
            <max_coordinate_error>0.15</max_coordinate_error>
        </ForwardDynamicsVerifier>
    </verifier>
</SpacetimeTool>
