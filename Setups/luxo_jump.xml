<?xml version="1.0" encoding="UTF-8"?>
<!-- The jumping Luxo lamp (Witkin & Kass 1988, section 5), the flagship: from rest in a crouch
     with its base at x = 0, jump 0.4 m forward, land, and come to rest.
     Contact schedule: heel and toe on the ground on [0, 0.4] s at x = -0.1 and 0.1 (the base at
     x = 0), flight on [0.4, 0.8] s, heel and toe on the ground again on [0.8, 1.2] s at x = 0.3
     and 0.5 (the base at x = 0.4). The contacts place the base: no pose constraint on it (it
     would repeat their rows), and its generated guess comes from the ground points (ContactPhase)
     with a free-fall arc in flight. The base is unactuated (UnactuatedDynamics: it moves only by
     the contact forces and gravity); the three joints are actuated.
     Objective: the seed's metric, the torque the joint springs do not supply,
     integral of sum_j (tau_j + k (q_j - q_rest,j))^2, with k = 1 N m/rad and the rest angles of
     the crouch (Models/luxo.osim's default pose: q_lower 1.0, q_upper 1.6, q_head -2.6 rad),
     plus a small jerk regularizer (weight 1e-8, about a sixth of the optimum's objective):
     without it the optimum exploits Hermite-Simpson's freedom to let accelerations alternate
     between nodes and midpoints (1000 rad/s^2 whips at takeoff that satisfy the law only at the
     points; the soundness check saw residuals of 144 N between them; with 1e-9 still 7 N and
     replay deviations of 0.14 rad, with 1e-8 5.6 N and 0.04 rad).
     Friction mu = 0.8. The initial guess is generated (the poses below interpolated in time).
     Verification: the open-loop replay of a stance on prescribed forces is unstable (a light base
     under a tall arm: deviations e-fold in a few hundredths of a second), so the verifier restarts
     from the solution's state every 0.05 s, at the phase boundaries and every 0.01 s in the
     window after touchdown, and each window must stay within 0.05 rad (measured: 0.0195 rad at
     most; most windows below 0.01). Why the touchdown window is cut finer (as in the heavy base
     and the double hop): the replay diverges fastest there. With one 0.05 s window it reached
     0.038 rad on this optimum, and 0.055 rad on the nearby optimum (15.506) that about a third of
     the solves reach when the initial guess is perturbed by 1e-9 (Tests/Benchmarks/RESULTS.md),
     whose residual of the law between the points is the same (5.5 N); with the finer window both
     stay near 0.02 rad. The takeoff and touchdown forces are zero (zero_force_at_transitions), as
     the motion's continuous accelerations require.
     Ipopt: Solve_Succeeded with the options below, in about 50 iterations; the count on this
     machine's path and its spread over guesses moved by 1e-9 are in Tests/Benchmarks/RESULTS.md
     (any change of rounding moves the path). -->
<SpacetimeTool name="luxo_jump">
    <num_threads>2</num_threads>
    <model_file>../Models/luxo.osim</model_file>
    <time_range>0 1.2</time_range>
    <parameterization>
        <HermiteSimpsonCollocation name="mesh">
            <num_intervals>60</num_intervals>
        </HermiteSimpsonCollocation>
    </parameterization>
    <objectives>
        <JointSpringEffort name="spring_effort">
            <coordinates>q_lower q_upper q_head</coordinates>
            <stiffness>1 1 1</stiffness>
            <rest_values>1.0 1.6 -2.6</rest_values>
        </JointSpringEffort>
        <SmoothnessRegularizer name="smoothness">
            <quantity>jerk</quantity>
            <weight>1e-8</weight>
        </SmoothnessRegularizer>
    </objectives>
    <constraints>
        <UnactuatedDynamics name="physics"/>
        <PoseAtTime name="crouched_at_rest">
            <time>start</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <PoseAtTime name="landed_crouched_at_rest">
            <time>end</time>
            <coordinates>q_lower q_upper q_head</coordinates>
            <values>1.0 1.6 -2.6</values>
            <speeds>0 0 0</speeds>
        </PoseAtTime>
        <ContactPhase name="takeoff">
            <markers>heel toe</markers>
            <time_interval>0 0.4</time_interval>
            <ground_points>-0.1 0 0.1 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
            <zero_force_at_transitions>true</zero_force_at_transitions>
        </ContactPhase>
        <ContactPhase name="landing">
            <markers>heel toe</markers>
            <time_interval>0.8 1.2</time_interval>
            <ground_points>0.3 0 0.5 0</ground_points>
            <friction_coefficient>0.8</friction_coefficient>
            <zero_force_at_transitions>true</zero_force_at_transitions>
        </ContactPhase>
        <NonPenetration name="feet_above_ground">
            <markers>heel toe</markers>
            <except_intervals>0 0.4 0.8 1.2</except_intervals>
        </NonPenetration>
        <NonPenetration name="head_above_ground">
            <markers>head</markers>
        </NonPenetration>
    </constraints>
    <verifier>
        <ForwardDynamicsVerifier name="replay">
            <restart_at_phase_boundaries>true</restart_at_phase_boundaries>
            <restart_times>0.05 0.10 0.15 0.20 0.25 0.30 0.35 0.45 0.50 0.55 0.60 0.65 0.70 0.75 0.81 0.82 0.83 0.84 0.85 0.90 0.95 1.00 1.05 1.10 1.15</restart_times>
            <max_coordinate_error>0.05</max_coordinate_error>
        </ForwardDynamicsVerifier>
    </verifier>
    <solver>
        <IpoptSolver name="ipopt">
            <max_iterations>500</max_iterations>
            <hessian_approximation>exact</hessian_approximation>
            <!-- spacetime's sparse LDL^T (IpoptSolver's class notes, Tests/Benchmarks/RESULTS.md):
                 the optimum MUMPS reaches, in half its time or less. -->
            <linear_solver>ldlt</linear_solver>
            <options>
                <!-- The step for the constraint multipliers that keeps the dual infeasibility
                     smallest (Ipopt's default, primal, needed 188 iterations here once). -->
                <option name="alpha_for_y" value="min-dual-infeas"/>
                <!-- The adaptive barrier update (Mehrotra's probing, Nocedal, Waechter and Waltz
                     2009): fewer iterations on the Luxo setups (Tests/Benchmarks/RESULTS.md). -->
                <option name="mu_strategy" value="adaptive"/>
                <!-- No second-order corrections. With ldlt, IpoptSolver takes each search
                     direction as solved (fast_step_computation); then 16 guesses moved by 1e-9
                     (the benchmark's perturb-guess option: what another CPU's rounding does to
                     the path) took 44 to 63 iterations without corrections, median 46.5, against
                     47 to 75, median 55, with them; each solve replayed, the same two optima
                     (Tests/Benchmarks/RESULTS.md, 2026-12-18). -->
                <option name="max_soc" value="0"/>
            </options>
        </IpoptSolver>
    </solver>
</SpacetimeTool>
