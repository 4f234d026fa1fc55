<!-- expect: models/luxo_guess_in_degrees.sto line 9: at t = 1 s, value 60 of coordinate 'q_lower' is outside its range [0.1, 3] rad in the model; did you mean radians? 60 degrees is 1.0472 rad -->
<SpacetimeTool name="guess_in_degrees">
    <model_file>../../Models/luxo.osim</model_file>
    <time_range>0 1</time_range>
    <initial_guess>models/luxo_guess_in_degrees.sto</initial_guess>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>10</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <Effort name="effort"/>
    </objectives>
    <solver>
        <IpoptSolver name="ipopt"/>
    </solver>
</SpacetimeTool>
