<?xml version="1.0" encoding="UTF-8"?>
<!-- Problem B: as particle_A, with the jet's thrust limited to |f_i| <= 11 N (gravity alone
     needs 9.81 N). The spacetime particle (Witkin & Kass 1988, section 3): a 1 kg point mass with a jet that
     can push in any direction, flown in the vertical plane from a = (0, 0) at rest to b = (1, 0)
     in T = 1 s on the least fuel, dt * sum_i |f_i|^2, on the seed's 20-interval mesh.
     Continuous optimum: 3 m^2 [dx^2 + (dy + g T^2 / 2)^2] / T^3 = 75.18 (n -> infinity).
     Verified at the verifier's defaults: PiecewiseLinear's "at rest at t = 0" (q_1 = q_0, the
     seed's) makes the speed zero at t = h/2, so the open-loop replay drifts by O(h), drift the
     motion's own first-order kinematics explain (the report gives both). -->
<SpacetimeTool name="particle_B">
    <model_file>../Models/particle.osim</model_file>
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
        <ForceMagnitudeLimit name="thrust_limit">
            <coordinates>tx ty</coordinates>
            <max_magnitude>11</max_magnitude>
        </ForceMagnitudeLimit>
    </constraints>
    <solver>
        <IpoptSolver name="ipopt">
        </IpoptSolver>
    </solver>
</SpacetimeTool>
