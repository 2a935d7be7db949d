"""The JSBSim adapter: the FDM factory, the plant, gear/touchdown, speed control, linearization."""
