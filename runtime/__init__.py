"""Runtime: plants, trajectories, sampled-data loop, experiments (imports robofish.generated only)."""
