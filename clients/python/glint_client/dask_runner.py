"""Dask runner: a survey spread over Dask workers, its parts merged into the result of one run.

A ``glint.survey/1`` document is cut into N deterministic shards (``glint survey --shard i/N``:
curve c belongs to shard c mod N); each Dask task runs one shard with the worker's local
``glint`` and sends its shard folder back as file contents (no shared file system needed), and
the client joins them with ``glint survey merge``. Every curve is a pure function of (survey,
curve index), so the merged folder — survey.csv, survey.json, the histograms — is byte-identical
to ``glint survey`` run in one process.

A list of ``glint.scenario/1`` documents (or {"scenarios": [...]}) is also accepted: one task per
scenario, each through a Glint service (``service_url``) or the local ``glint simulate``.
"""
from __future__ import annotations

import json
import os
import subprocess
import tempfile
from typing import Any, Dict, List, Optional

import numpy as np

from .client import GlintClient, rows_to_arrays


def _glint(glint: str, assets: Optional[str], *args: str, timeout_s: float = 86400) -> None:
    cmd = [glint, "--quiet"] + (["--assets", assets] if assets else []) + list(args)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[:4])}... exited {p.returncode}: {p.stderr.strip()}")


def run_scenario_local(scenario: dict, glint: str = "glint", assets: Optional[str] = None,
                       timeout_s: float = 3600) -> Dict[str, np.ndarray]:
    """`glint simulate` in a temporary folder; the light curve as arrays."""
    with tempfile.TemporaryDirectory(prefix="glint-dask-") as d:
        path = os.path.join(d, "scenario.json")
        with open(path, "w") as f:
            json.dump(scenario, f)
        _glint(glint, assets, "simulate", path, "--out", d, timeout_s=timeout_s)
        with open(os.path.join(d, "lightcurve.json")) as f:
            return rows_to_arrays(json.load(f))


def run_shard(survey: dict, index: int, count: int, glint: str = "glint", assets: Optional[str] = None,
              threads: int = 1, keep: str = "spectra") -> Dict[str, bytes]:
    """`glint survey --shard index/count` in a temporary folder; the folder's files by relative path."""
    with tempfile.TemporaryDirectory(prefix="glint-shard-") as d:
        path = os.path.join(d, "survey.json")
        with open(path, "w") as f:
            json.dump(survey, f)
        out = os.path.join(d, "out")
        _glint(glint, assets, "survey", path, "--out", out, "--shard", f"{index}/{count}", "--threads", str(threads),
               "--keep", keep)
        files = {}
        for root, _, names in os.walk(out):
            for n in names:
                full = os.path.join(root, n)
                with open(full, "rb") as f:
                    files[os.path.relpath(full, out)] = f.read()
        return files


def _inline_base(survey: dict) -> dict:
    """The workers get the document alone: a base given as a path is read here and inlined."""
    if isinstance(survey.get("base"), str):
        survey = dict(survey)
        with open(survey["base"]) as f:
            survey["base"] = json.load(f)
    return survey


def _run_one(scenario: dict, service_url: Optional[str], token: Optional[str], glint: str,
             assets: Optional[str]) -> Dict[str, np.ndarray]:
    if service_url:
        return GlintClient(service_url, token=token).simulate(scenario)
    return run_scenario_local(scenario, glint=glint, assets=assets)


def _scenarios_of(spec: Any) -> List[dict]:
    if isinstance(spec, dict) and "scenarios" in spec:
        spec = spec["scenarios"]
    if not isinstance(spec, list) or not all(isinstance(s, dict) for s in spec):
        raise TypeError("spec: expected a glint.survey/1 document, a list of glint.scenario/1 documents "
                        "or {'scenarios': [...]}")
    return spec


def is_survey(spec: Any) -> bool:
    return isinstance(spec, dict) and spec.get("schema") == "glint.survey/1"


def run_survey(spec: Any, dask_client, service_url: Optional[str] = None, token: Optional[str] = None,
               glint: str = "glint", assets: Optional[str] = None, shards: Optional[int] = None,
               out_dir: Optional[str] = None, keep: str = "spectra") -> Any:
    """Runs `spec` on `dask_client` (a distributed.Client).

    A glint.survey/1 document: `shards` tasks (default: one per Dask worker thread), each
    `glint survey --shard i/N` on its worker, merged with `glint survey merge` into `out_dir`
    (default: a new temporary folder). Returns {"out_dir": ..., "summary": survey.json}.

    A list of scenarios: one task per scenario; the light curves as arrays, in spec order.
    """
    if is_survey(spec):
        survey = _inline_base(spec)
        n = shards or max(1, sum(dask_client.nthreads().values()))
        futures = [dask_client.submit(run_shard, survey, i, n, glint, assets, 1, keep, pure=False) for i in range(n)]
        parts = dask_client.gather(futures)
        out_dir = out_dir or tempfile.mkdtemp(prefix="glint-survey-")
        with tempfile.TemporaryDirectory(prefix="glint-shards-") as d:
            dirs = []
            for i, files in enumerate(parts):
                sd = os.path.join(d, f"shard{i}")
                for rel, data in files.items():
                    os.makedirs(os.path.dirname(os.path.join(sd, rel)), exist_ok=True)
                    with open(os.path.join(sd, rel), "wb") as f:
                        f.write(data)
                dirs.append(sd)
            _glint(glint, assets, "survey", "merge", *dirs, "--out", out_dir)
        with open(os.path.join(out_dir, "survey.json")) as f:
            return {"out_dir": out_dir, "summary": json.load(f)}
    scenarios = _scenarios_of(spec)
    futures = [dask_client.submit(_run_one, s, service_url, token, glint, assets, pure=False) for s in scenarios]
    return dask_client.gather(futures)
