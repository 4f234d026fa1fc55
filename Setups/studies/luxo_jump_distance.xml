<?xml version="1.0" encoding="UTF-8"?>
<!-- The Luxo jump (../luxo_jump.xml) over distances from 0.2 to 0.6 m in 9 steps: the landing
     phase's ground points (heel and toe, x then y) move with the distance; the takeoff stays at
     x = -0.1 and 0.1. Each distance is one run with the setup's mesh refinement and verification.
     Run: spacetime-tool study Setups/studies/luxo_jump_distance.xml -->
<SpacetimeStudy name="luxo_jump_distance">
    <setup_file>../luxo_jump.xml</setup_file>
    <sweeps>
        <Sweep name="distance">
            <path>constraints/landing/ground_points</path>
            <from>0.1 0 0.3 0</from>
            <to>0.5 0 0.7 0</to>
            <count>9</count>
        </Sweep>
    </sweeps>
</SpacetimeStudy>
