"""Client for the Glint HTTP API (``glint serve``)."""
from .client import GlintClient, GlintError, rows_to_arrays
from .dask_runner import run_scenario_local, run_shard, run_survey

__all__ = ["GlintClient", "GlintError", "rows_to_arrays", "run_survey", "run_scenario_local", "run_shard"]
