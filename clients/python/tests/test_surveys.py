"""Survey jobs over HTTP: the summary equals `glint survey` run locally (same bytes), progress
counts curves, cancellation, restart resumes from the finished curves, and every refusal names
its field (a base given as a path, a file key, a bad variation, the work budget, ids, files)."""
import json
import re
import signal
import time

import pytest
import requests

from conftest import Server, run_cli, small_survey, wait_state
from glint_client import GlintClient, GlintError

FILES = ("survey.csv", "survey.json", "histogram_dominant.csv", "histogram_dominant.png",
         "histogram_second.csv", "histogram_second.png")


def err(r):
    e = r.json()["error"]
    assert set(e) == {"code", "message", "field"}
    return e


def local_survey(tmp_path, survey, name="local", *extra):
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(survey))
    run_cli("survey", str(path), "--out", str(tmp_path / name), *extra)
    return tmp_path / name


@pytest.fixture(scope="module")
def client(shared_server):
    return GlintClient(shared_server.url)


def test_survey_over_http_equals_cli(client, tmp_path):
    s = small_survey(curves=3)
    out = client.submit_survey(s, wait=True)
    job = out["job"]
    assert job["state"] == "done" and job["kind"] == "survey"
    assert job["curves_done"] == job["curves_total"] == 3 and job["progress"] == 1.0
    assert job["result"] == "/v1/surveys/" + job["id"]
    local = local_survey(tmp_path, s)
    for name in FILES:
        assert client.survey_file(job["id"], name) == (local / name).read_bytes(), name
    assert out["survey"] == json.loads((local / "survey.json").read_text())
    assert client.survey(job["id"]) == out["survey"]
    assert client.survey_csv(job["id"]) == (local / "survey.csv").read_text()
    r = requests.get(client.url + f"/v1/surveys/{job['id']}", headers={"Accept": "text/csv"})
    assert r.headers["Content-Type"].startswith("text/csv") and r.text == (local / "survey.csv").read_text()
    png = requests.get(client.url + f"/v1/surveys/{job['id']}/histogram_dominant.png")
    assert png.headers["Content-Type"] == "image/png" and png.content[:4] == b"\x89PNG"
    # A survey job is not a light curve, and a light-curve route says so.
    r = requests.get(client.url + f"/v1/lightcurves/{job['id']}")
    assert r.status_code == 404 and err(r)["field"] == "id"


def test_survey_refusals(shared_server, tmp_path):
    url = shared_server.url + "/v1/surveys"
    s = small_survey()
    s["base"] = "/etc/passwd"
    r = requests.post(url, json=s)
    assert r.status_code == 400 and err(r)["code"] == "file_reference_refused" and err(r)["field"] == "/base"
    s = small_survey()
    s["base"]["attitude"] = {"model": "tabulated", "file": "/etc/passwd"}
    r = requests.post(url, json=s)
    assert r.status_code == 400 and err(r)["field"] == "/base/attitude/file"
    # A bad variation: the same field and message as `glint survey` gives.
    s = small_survey()
    s["variations"] = [{"parameter": "p_phi_s", "values": [-3]}]
    r = requests.post(url, json=s)
    e = err(r)
    assert r.status_code == 400 and e["field"] == "/variations/0/values/0"
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(s))
    cli = run_cli("survey", str(p), "--out", str(tmp_path / "bad"), check=False)
    assert cli.returncode == 2 and cli.stderr.strip() == f"glint: error: {e['field']}: {e['message']}"
    r = requests.post(url, json={"schema": "glint.survey/1"})
    assert r.status_code == 400 and err(r)["field"] == "/base"
    r = requests.post(url, data="{nope")
    assert r.status_code == 400 and err(r)["code"] == "invalid_json"
    # The budget sums the curves: 40 curves of a day at 1 s cadence, 256² pixels, 64 spp.
    s = small_survey(curves=40, duration_s=86400)
    s["base"]["time"]["cadence_s"] = 1
    s["base"]["render"].update({"resolution": 256, "spp": 64})
    r = requests.post(url, json=s)
    e = err(r)
    cost = 40 * 86401 * 256 * 256 * 64
    assert r.status_code == 422 and e["code"] == "work_budget_exceeded"
    assert f"{cost:.4g}" in e["message"] and "2e+10" in e["message"] and "--max-work-samples" in e["message"]
    base = shared_server.url + "/v1/surveys/"
    assert requests.get(base + "0" * 32).status_code == 404
    r = requests.get(base + "../../etc")
    assert r.status_code in (400, 404)
    r = requests.get(base + "nothex")
    assert r.status_code == 400 and err(r)["field"] == "id"
    r = requests.get(base + "0" * 32 + "/passwd")
    assert r.status_code == 400 and err(r)["field"] == "file"
    r = requests.get(base + "0" * 32 + "?format=xml")
    assert r.status_code == 400 and err(r)["field"] == "format"


def test_survey_cancel_and_not_done(make_server):
    s = make_server(["--workers", "1", "--job-threads", "1"])
    c = GlintClient(s.url)
    jid = c.submit_survey(small_survey(curves=30, duration_s=1800))["id"]
    wait_state(c, jid, ("running",))
    r = requests.get(s.url + f"/v1/surveys/{jid}")
    assert r.status_code == 409 and err(r)["code"] == "job_not_done"
    c.cancel(jid)
    j = wait_state(c, jid, ("cancelled", "done", "failed"))
    assert j["state"] == "cancelled" and j["curves_done"] < 30
    with pytest.raises(GlintError):
        c.wait(jid)


def test_survey_resumes_after_sigkill(tmp_path):
    survey = small_survey(curves=8, duration_s=1800)
    s = Server(tmp_path / "data", ["--workers", "1", "--job-threads", "1"]).start()
    c = GlintClient(s.url)
    jid = c.submit_survey(survey)["id"]
    deadline = time.monotonic() + 120
    while c.job(jid)["curves_done"] < 2:
        assert time.monotonic() < deadline
        time.sleep(0.02)
    s.proc.send_signal(signal.SIGKILL)
    s.proc.wait(timeout=10)
    s2 = Server(tmp_path / "data", ["--workers", "1", "--job-threads", "2"]).start()
    try:
        c2 = GlintClient(s2.url)
        j = c2.job(jid)
        assert j["state"] in ("queued", "running")
        j = wait_state(c2, jid, ("done", "failed", "cancelled"))
        assert j["state"] == "done", j
        local = local_survey(tmp_path, survey)
        for name in FILES:
            assert c2.survey_file(jid, name) == (local / name).read_bytes(), name
        m = re.search(r"survey resumed: (\d+) of 8 curves were finished", s2.read_log())
        assert m and int(m.group(1)) >= 2, s2.read_log()  # continued, not started over
    finally:
        s2.stop()
