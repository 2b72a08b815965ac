"""The world and its clock: scenario config, demand, shuttle policies, the co-simulation loop,
ground truth, stationary counters, experiments and the ``campus-mod`` command line."""
