"""Dask runner: the scenarios of a survey spread over Dask workers, results merged in order.

Until `glint survey --shard i/N` exists, a survey spec is a list of glint.scenario/1 documents
(or {"scenarios": [...]}); each becomes one task. A task either calls a Glint service
(``service_url``, e.g. a service beside each worker) or runs the local ``glint simulate``.
Results are a pure function of each scenario, so the merged survey equals a local run.
"""
from __future__ import annotations

import json
import os
import subprocess
import tempfile
from typing import Any, Dict, List, Optional

import numpy as np

from .client import GlintClient, rows_to_arrays


def run_scenario_local(scenario: dict, glint: str = "glint", assets: Optional[str] = None,
                       timeout_s: float = 3600) -> Dict[str, np.ndarray]:
    """`glint simulate` in a temporary folder; the light curve as arrays."""
    with tempfile.TemporaryDirectory(prefix="glint-dask-") as d:
        path = os.path.join(d, "scenario.json")
        with open(path, "w") as f:
            json.dump(scenario, f)
        cmd = [glint, "--quiet"] + (["--assets", assets] if assets else []) + ["simulate", path, "--out", d]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
        if p.returncode != 0:
            raise RuntimeError(f"glint simulate exited {p.returncode}: {p.stderr.strip()}")
        with open(os.path.join(d, "lightcurve.json")) as f:
            return rows_to_arrays(json.load(f))


def _run_one(scenario: dict, service_url: Optional[str], token: Optional[str], glint: str,
             assets: Optional[str]) -> Dict[str, np.ndarray]:
    if service_url:
        return GlintClient(service_url, token=token).simulate(scenario)
    return run_scenario_local(scenario, glint=glint, assets=assets)


def _scenarios_of(spec: Any) -> List[dict]:
    if isinstance(spec, dict) and "scenarios" in spec:
        spec = spec["scenarios"]
    if isinstance(spec, dict) and str(spec.get("schema", "")).startswith("glint.survey"):
        raise NotImplementedError("glint.survey specs need `glint survey --shard i/N`; pass a list of scenarios")
    if not isinstance(spec, list) or not all(isinstance(s, dict) for s in spec):
        raise TypeError("spec: expected a list of glint.scenario/1 documents or {'scenarios': [...]}")
    return spec


def run_survey(spec: Any, dask_client, service_url: Optional[str] = None, token: Optional[str] = None,
               glint: str = "glint", assets: Optional[str] = None) -> List[Dict[str, np.ndarray]]:
    """One task per scenario on `dask_client` (a distributed.Client); the curves in spec order."""
    scenarios = _scenarios_of(spec)
    futures = [dask_client.submit(_run_one, s, service_url, token, glint, assets, pure=False) for s in scenarios]
    return dask_client.gather(futures)
