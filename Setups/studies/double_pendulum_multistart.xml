<?xml version="1.0" encoding="UTF-8"?>
<!-- A multi-start of the double pendulum swing-up on Hermite-Simpson 50 intervals: 16 starts, each
     the generated guess changed smoothly at random (MultiStart's defaults). study.csv and the
     printed summary say which local optima the starts reach and how many reach each.
     Run: spacetime-tool study Setups/studies/double_pendulum_multistart.xml -->
<SpacetimeStudy name="double_pendulum_multistart">
    <setup_file>double_pendulum_hermite_simpson.xml</setup_file>
    <multi_start>
        <MultiStart name="starts">
            <starts>16</starts>
            <seed>1</seed>
        </MultiStart>
    </multi_start>
</SpacetimeStudy>
