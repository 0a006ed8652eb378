"""Runtime: plants, trajectories, sampled-data loop, experiments (imports robofish.generated only).

Notebook API: ``robofish.runtime.scenario.Scenario(...).run() -> Result`` (``result.py``); the paper's study:
``robofish.runtime.experiments.run_study`` / ``robofish reproduce``; see docs/runtime.md.
"""
