"""HTTP client: jobs, results as NumPy / pandas / astropy, renders, tables, catalogue."""
from __future__ import annotations

import os
import sys
import time
from typing import Any, Dict, Optional

import numpy as np
import requests


class GlintError(Exception):
    """An error answer of the service: HTTP status and the {"code", "message", "field"} body."""

    def __init__(self, status: int, code: str, message: str, field: str = "", retry_after: Optional[float] = None):
        super().__init__(f"{status} {code}: {field + ': ' if field else ''}{message}")
        self.status, self.code, self.message, self.field, self.retry_after = status, code, message, field, retry_after


def rows_to_arrays(document: Dict[str, Any]) -> Dict[str, np.ndarray]:
    """lightcurve.json rows -> one array per column (float, NaN for empty cells; text columns as str)."""
    columns = document["columns"]
    rows = document["rows"]
    out: Dict[str, np.ndarray] = {}
    for c in columns:
        values = [r.get(c) for r in rows]
        if any(isinstance(v, str) for v in values):
            out[c] = np.array(["" if v is None else v for v in values], dtype=object)
        else:
            out[c] = np.array([np.nan if v is None else v for v in values], dtype=float)
    return out


class GlintClient:
    def __init__(self, url: str = "http://127.0.0.1:8080", token: Optional[str] = None, timeout: float = 120.0):
        self.url = url.rstrip("/")
        self.timeout = timeout
        self.session = requests.Session()
        if token:
            self.session.headers["Authorization"] = f"Bearer {token}"

    # -- plumbing --------------------------------------------------------------------------
    def _request(self, method: str, path: str, **kw) -> requests.Response:
        kw.setdefault("timeout", self.timeout)
        r = self.session.request(method, self.url + path, **kw)
        if r.status_code >= 400:
            try:
                e = r.json()["error"]
                code, message, field = e.get("code", ""), e.get("message", ""), e.get("field", "")
            except Exception:
                code, message, field = "http_error", r.text[:500], ""
            ra = r.headers.get("Retry-After")
            raise GlintError(r.status_code, code, message, field, float(ra) if ra else None)
        return r

    def _json(self, method: str, path: str, **kw) -> Any:
        return self._request(method, path, **kw).json()

    # -- service ---------------------------------------------------------------------------
    def health(self) -> dict:
        return self._json("GET", "/healthz")

    def ready(self) -> dict:
        return self._json("GET", "/readyz")

    def metrics(self) -> str:
        return self._request("GET", "/metrics").text

    def openapi(self) -> dict:
        return self._json("GET", "/v1/openapi.json")

    # -- light-curve jobs ------------------------------------------------------------------
    def submit(self, scenario: dict, wait: bool = False) -> dict:
        """Queues a scenario; returns the job (or {"job", "lightcurve"} when wait=True finished in time)."""
        return self._json("POST", "/v1/lightcurves", json=scenario, params={"wait": "true"} if wait else None)

    def job(self, job_id: str) -> dict:
        return self._json("GET", f"/v1/jobs/{job_id}")

    def cancel(self, job_id: str) -> dict:
        return self._json("DELETE", f"/v1/jobs/{job_id}")

    def wait(self, job_id: str, timeout: Optional[float] = None, poll_s: float = 0.2, progress: bool = False) -> dict:
        """Polls until the job is final; raises GlintError for a failed or cancelled job, TimeoutError past timeout."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            j = self.job(job_id)
            if progress:
                eta = j.get("eta_s")
                unit = "curves" if j.get("kind") == "survey" else "epochs"
                sys.stderr.write(f"\r{j['state']:9s} {100 * j['progress']:5.1f}%  {j[unit + '_done']}/{j[unit + '_total']} {unit}"
                                 + (f"  ETA {eta:.0f} s" if eta is not None else "") + "   ")
                sys.stderr.flush()
            if j["state"] in ("done", "failed", "cancelled"):
                if progress:
                    sys.stderr.write("\n")
                if j["state"] != "done":
                    e = j.get("error") or {"code": j["state"], "message": f"the job is {j['state']}", "field": ""}
                    raise GlintError(409, e.get("code", ""), e.get("message", ""), e.get("field", ""))
                return j
            if deadline is not None and time.monotonic() > deadline:
                raise TimeoutError(f"job {job_id} still {j['state']} after {timeout} s")
            time.sleep(poll_s)

    def lightcurve(self, job_id: str) -> dict:
        return self._json("GET", f"/v1/lightcurves/{job_id}")

    def lightcurve_csv(self, job_id: str) -> str:
        return self._request("GET", f"/v1/lightcurves/{job_id}", params={"format": "csv"}).text

    def lightcurve_arrays(self, job_id: str) -> Dict[str, np.ndarray]:
        return rows_to_arrays(self.lightcurve(job_id))

    def lightcurve_dataframe(self, job_id: str):
        import pandas as pd  # optional dependency

        doc = self.lightcurve(job_id)
        df = pd.DataFrame(doc["rows"], columns=doc["columns"])
        df["epoch_utc"] = pd.to_datetime(df["epoch_utc"], utc=True)
        return df

    def lightcurve_table(self, job_id: str):
        from astropy.table import Table  # optional dependency

        a = self.lightcurve_arrays(job_id)
        return Table({k: v for k, v in a.items()})

    def lightcurve_timeseries(self, job_id: str):
        from astropy.time import Time
        from astropy.timeseries import TimeSeries

        a = self.lightcurve_arrays(job_id)
        t = Time([s.rstrip("Z") for s in a.pop("epoch_utc")], format="isot", scale="utc")
        return TimeSeries(time=t, data={k: v for k, v in a.items() if v.dtype != object})

    def plot_png(self, job_id: str) -> bytes:
        return self._request("GET", f"/v1/lightcurves/{job_id}/plot.png").content

    def frame(self, job_id: str, epoch: int, ext: str = "png") -> bytes:
        return self._request("GET", f"/v1/lightcurves/{job_id}/frames/{int(epoch)}.{ext}").content

    def simulate(self, scenario: dict, timeout: Optional[float] = None, progress: bool = False) -> Dict[str, np.ndarray]:
        """Submit, wait, fetch: the light curve as arrays."""
        j = self.submit(scenario)
        self.wait(j["id"], timeout=timeout, progress=progress)
        return self.lightcurve_arrays(j["id"])

    # -- survey jobs -----------------------------------------------------------------------
    SURVEY_FILES = ("survey.csv", "survey.json", "histogram_dominant.csv", "histogram_dominant.png",
                    "histogram_second.csv", "histogram_second.png")

    def submit_survey(self, survey: dict, wait: bool = False) -> dict:
        """Queues a glint.survey/1 document (base scenario inline); returns the job (or
        {"job", "survey"} when wait=True finished in time). Progress counts curves."""
        return self._json("POST", "/v1/surveys", json=survey, params={"wait": "true"} if wait else None)

    def survey(self, job_id: str) -> dict:
        """survey.json of a finished survey job."""
        return self._json("GET", f"/v1/surveys/{job_id}")

    def survey_csv(self, job_id: str) -> str:
        return self._request("GET", f"/v1/surveys/{job_id}", params={"format": "csv"}).text

    def survey_file(self, job_id: str, name: str) -> bytes:
        """One summary file by name (SURVEY_FILES), as bytes."""
        return self._request("GET", f"/v1/surveys/{job_id}/{name}").content

    def run_survey(self, survey: dict, out_dir: Optional[str] = None, timeout: Optional[float] = None,
                   progress: bool = False) -> dict:
        """Submit, wait, fetch: survey.json; with out_dir, every summary file is written there too."""
        j = self.submit_survey(survey)
        self.wait(j["id"], timeout=timeout, progress=progress)
        if out_dir is not None:
            os.makedirs(out_dir, exist_ok=True)
            for name in self.SURVEY_FILES:
                with open(os.path.join(out_dir, name), "wb") as f:
                    f.write(self.survey_file(j["id"], name))
        return self.survey(j["id"])

    # -- synchronous -----------------------------------------------------------------------
    def render(self, image: Optional[str] = None, engine: Optional[str] = None, view: Optional[str] = None,
               **request) -> Any:
        """POST /v1/render. request: model=, sun_dir_body=, obs_dir_body=, ... or scenario=, epoch_utc=.
        image None: the JSON summary; "png" / "exr": the image bytes. engine: "pathtrace" | "raster";
        view: a raster debug view ("shaded", "normals", "parts", "wire", "overlay"), answered as PNG bytes."""
        accept = {None: "application/json", "png": "image/png", "exr": "image/x-exr"}[image]
        params = {k: v for k, v in (("engine", engine), ("view", view)) if v is not None}
        r = self._request("POST", "/v1/render", json=request, headers={"Accept": accept}, params=params or None)
        return r.content if image is not None or view is not None else r.json()

    def geometry(self, scenario: dict, fmt: str = "json") -> Any:
        r = self._request("POST", "/v1/geometry", json=scenario, params={"format": fmt})
        return r.json() if fmt == "json" else r.text

    def attitude(self, scenario: dict, fmt: str = "json") -> Any:
        r = self._request("POST", "/v1/attitude", json=scenario, params={"format": fmt})
        return r.json() if fmt == "json" else r.text

    # -- catalogue -------------------------------------------------------------------------
    def models(self) -> list:
        return self._json("GET", "/v1/models")["models"]

    def model(self, name: str) -> dict:
        return self._json("GET", f"/v1/models/{name}")

    def model_preview(self, name: str) -> bytes:
        return self._request("GET", f"/v1/models/{name}/preview.png").content

    def bands(self) -> dict:
        return self._json("GET", "/v1/bands")["bands"]

    def sites(self) -> dict:
        return self._json("GET", "/v1/sites")["sites"]
