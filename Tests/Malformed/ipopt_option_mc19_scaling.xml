<!-- expect: line 31: 'mc19' needs HSL's MC19 -->
<SpacetimeTool name="ipopt_option_mc19_scaling">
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
        <IpoptSolver name="ipopt">
            <linear_solver>ldlt</linear_solver>
            <options>
                <option name="acceptable_iter" value="10"/>
                <option name="linear_system_scaling" value="mc19"/>
            </options>
        </IpoptSolver>
    </solver>
</SpacetimeTool>
