<!-- expect: line 6: false, and coordinate 'theta' is unactuated with no constraint on it -->
<SpacetimeTool name="law_off_with_a_free_coordinate">
    <model_file>../../Models/cartpole.osim</model_file>
    <time_range>0 2</time_range>
    <!-- The law dropped, and nothing constrains the pole: its motion would be the optimizer's whim. -->
    <unactuated_dynamics>false</unactuated_dynamics>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>20</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <constraints>
        <PoseAtTime name="cart_moves">
            <time>end</time>
            <coordinates>x</coordinates>
            <values>1</values>
        </PoseAtTime>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
