"""Every route of API v1 against a real server: success, and the failures each route has.
Results are compared with the CLI run on the same input (same pipeline, same bytes)."""
import json
import math
import os
import time

import numpy as np
import pytest
import requests

from conftest import ASSETS, run_cli, small_scenario
from glint_client import GlintClient, GlintError

PNG = b"\x89PNG\r\n\x1a\n"
EXR = b"\x76\x2f\x31\x01"
RENDER = {"model": "goes8", "sun_dir_body": [1, 0, 0], "obs_dir_body": [0.8, 0.6, 0], "resolution": 64, "spp": 16}


def err(r):
    assert r.headers["Content-Type"].startswith("application/json")
    e = r.json()["error"]
    assert set(e) == {"code", "message", "field"}
    return e


@pytest.fixture(scope="module")
def client(shared_server):
    return GlintClient(shared_server.url)


@pytest.fixture(scope="module")
def done_job(client):
    out = client.submit(small_scenario(frames_every=4), wait=True)
    assert out["job"]["state"] == "done"
    return out


def test_health_ready_metrics(shared_server, client):
    assert client.health() == {"status": "ok"}
    r = client.ready()
    assert r["status"] == "ready" and r["queue_capacity"] == 16
    m = client.metrics()
    assert "# TYPE glint_http_requests_total counter" in m
    assert 'glint_http_requests_total{method="GET",route="/healthz",status="200"}' in m
    assert 'glint_jobs{state="queued"}' in m and "glint_queue_length " in m
    assert requests.get(shared_server.url + "/metrics").headers["Content-Type"].startswith("text/plain")


def test_lightcurve_wait_matches_cli(client, done_job, tmp_path):
    job = done_job["job"]
    assert job["epochs_done"] == job["epochs_total"] == 13 and job["progress"] == 1.0
    # The same scenario through `glint simulate`: identical rows (the pipeline is deterministic).
    path = tmp_path / "s.json"
    path.write_text(json.dumps(small_scenario(frames_every=4)))
    run_cli("simulate", str(path), "--out", str(tmp_path / "out"))
    cli = json.loads((tmp_path / "out" / "lightcurve.json").read_text())
    assert done_job["lightcurve"]["rows"] == cli["rows"]
    assert client.lightcurve_csv(job["id"]) == (tmp_path / "out" / "lightcurve.csv").read_text()


def test_lightcurve_results(shared_server, client, done_job):
    jid = done_job["job"]["id"]
    a = client.lightcurve_arrays(jid)
    assert len(a["t_s"]) == 13 and np.all(np.diff(a["t_s"]) == 5)
    r = requests.get(f"{shared_server.url}/v1/lightcurves/{jid}", headers={"Accept": "text/csv"})
    assert r.headers["Content-Type"].startswith("text/csv") and r.text.startswith("epoch_utc,t_s,")
    assert client.plot_png(jid).startswith(PNG)
    assert client.frame(jid, 4).startswith(PNG)
    for bad, status in (("5.png", 404), ("x.png", 400), ("4.gif", 400), ("-1.png", 400)):
        r = requests.get(f"{shared_server.url}/v1/lightcurves/{jid}/frames/{bad}")
        assert r.status_code == status, bad
        err(r)
    r = requests.get(f"{shared_server.url}/v1/lightcurves/{jid}?format=xml")
    assert r.status_code == 400 and err(r)["field"] == "format"


def test_job_lifecycle_and_cancel(shared_server, client):
    # A long job: cancelled while queued or running; its results never appear.
    j = client.submit(small_scenario(duration_s=3000, cadence_s=1, resolution=64, spp=16))
    r = requests.get(f"{shared_server.url}/v1/lightcurves/{j['id']}")
    assert r.status_code == 409 and err(r)["code"] == "job_not_done"
    assert client.cancel(j["id"])["state"] in ("cancelled", "running")
    deadline = time.monotonic() + 30
    while client.job(j["id"])["state"] != "cancelled":
        assert time.monotonic() < deadline, "cancel did not take effect in 30 s"
        time.sleep(0.05)
    r = requests.delete(f"{shared_server.url}/v1/jobs/{j['id']}")
    assert r.status_code == 409 and err(r)["code"] == "job_finished"
    assert not os.path.exists(os.path.join(shared_server.data_dir, "results", j["id"]))


def test_job_ids(shared_server):
    for path, status, code in (("/v1/jobs/" + "0" * 32, 404, "unknown_job"), ("/v1/jobs/xyz", 400, "invalid_id"),
                               ("/v1/jobs/" + "G" * 32, 400, "invalid_id"), ("/v1/lightcurves/" + "a" * 32, 404, "unknown_job"),
                               ("/v1/lightcurves/abc/plot.png", 400, "invalid_id")):
        r = requests.get(shared_server.url + path)
        assert r.status_code == status, path
        assert err(r)["code"] == code
    r = requests.delete(shared_server.url + "/v1/jobs/" + "0" * 32)
    assert r.status_code == 404


def test_scenario_errors_match_cli(shared_server, tmp_path):
    """Malformed JSON, unknown keys, wrong types, out-of-range values, unknown models: the
    service's code/field/message are the CLI's `glint: error: <field>: <message>`."""
    base = small_scenario()
    cases = {
        "unknown_key": dict(base, colour="red"),
        "wrong_type": dict(base, time=dict(base["time"], cadence_s="5")),
        "out_of_range": dict(base, time=dict(base["time"], cadence_s=-5)),
        "unknown_model": dict(base, object={"model": "no_such_model"}),
        "unknown_site": dict(base, observer={"site": "Atlantis"}),
    }
    for name, doc in cases.items():
        r = requests.post(shared_server.url + "/v1/lightcurves", json=doc)
        assert r.status_code == 400, name
        e = err(r)
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps(doc))
        cli = run_cli("simulate", str(p), "--out", str(tmp_path / name), check=False)
        assert cli.returncode == 2, name
        expected = f"glint: error: {e['field']}: {e['message']}" if e["field"] else f"glint: error: {e['message']}"
        assert cli.stderr.strip() == expected, name
    r = requests.post(shared_server.url + "/v1/lightcurves", data="{not json")
    assert r.status_code == 400 and err(r)["code"] == "invalid_json"
    r = requests.post(shared_server.url + "/v1/lightcurves", data="")
    assert r.status_code == 400 and err(r)["code"] == "missing_body"


def test_work_budget(shared_server):
    big = small_scenario(duration_s=86400, cadence_s=1, resolution=512, spp=256)
    r = requests.post(shared_server.url + "/v1/lightcurves", json=big)
    assert r.status_code == 422
    e = err(r)
    cost = 86401 * 512 * 512 * 256
    assert e["code"] == "work_budget_exceeded" and "2e+10" in e["message"] and f"{cost:.4g}" in e["message"]
    r = requests.post(shared_server.url + "/v1/render", json=dict(RENDER, resolution=4096, spp=1024))
    assert r.status_code == 422 and "--max-render-samples" in err(r)["message"]


def test_render_json_matches_cli(client):
    out = client.render(**RENDER)
    # No seed on either side: the service and the CLI take the same default (one settings table).
    cli = json.loads(run_cli("render", "--model", "goes8", "--sun-dir", "1,0,0", "--obs-dir", "0.8,0.6,0",
                             "--resolution", "64", "--spp", "16").stdout)
    assert out["bands"]["V"]["intensity_m2"] == cli["bands"]["V"]["intensity_m2"]
    assert out["bands"]["V"]["intensity_sigma_m2"] == cli["bands"]["V"]["intensity_sigma_m2"]
    assert out["phase_angle_deg"] == pytest.approx(math.degrees(math.acos(0.8)), abs=1e-9)


def test_render_magnitude_closed_form(client):
    out = client.render(range_m=4.0e7, **RENDER)
    v = client.bands()["V"]
    intensity = out["bands"]["V"]["intensity_m2"]
    # m = m_sun(1 au) - 2.5 log10(I / d^2), the object at 1 au from the Sun.
    assert out["bands"]["V"]["mag"] == pytest.approx(v["sun_mag_1au"] - 2.5 * math.log10(intensity / 4.0e7 ** 2), abs=1e-9)


def test_render_images_and_scenario(shared_server, client):
    assert client.render(image="png", **RENDER).startswith(PNG)
    assert client.render(image="exr", **RENDER).startswith(EXR)
    s = small_scenario()
    out = client.render(scenario=s, epoch_utc="2005-04-20T05:00:05Z")
    assert out["epoch_utc"].startswith("2005-04-20T05:00:05")
    assert out["bands"]["V"]["mag"] is not None and out["range_m"] > 3.5e7
    assert client.render(image="png", scenario=s).startswith(PNG)
    for body, field in ((dict(RENDER, model="nope"), "/model"), (dict(RENDER, spp="x"), "/spp"),
                        (dict(RENDER, obs_dir_body=[1, 0, 0]), "/obs_dir_body"), (dict(RENDER, extra=1), "/extra"),
                        ({"scenario": dict(s, colour=1)}, "/scenario/colour")):
        r = requests.post(shared_server.url + "/v1/render", json=body)
        assert r.status_code == 400, body
        assert err(r)["field"] == field


def test_render_epoch_is_the_light_curves_view(client, done_job):
    # The tumbling attitude's initial state stays at start_utc: a render at an epoch sees what
    # the light curve saw there (it once re-based start_utc, so every epoch showed the first).
    a = client.lightcurve_arrays(done_job["job"]["id"])
    out = client.render(scenario=small_scenario(), epoch_utc="2005-04-20T05:00:40Z")
    k = int(np.argmin(np.abs(np.asarray(a["t_s"]) - 40.0)))
    for name in ("sun", "obs"):
        want = [a[f"{name}_dir_body_{c}"][k] for c in "xyz"]
        assert out[f"{name}_dir_body"] == pytest.approx(want, abs=1e-9), name
    for epoch in ("2005-04-20T04:00:00Z", "2095-04-20T05:00:00Z"):  # before start_utc; far past the end
        r = client.session.post(client.url + "/v1/render", json={"scenario": small_scenario(), "epoch_utc": epoch})
        assert r.status_code == 400 and err(r)["field"] == "/epoch_utc", epoch


def test_render_raster_engine_and_views(shared_server, client, tmp_path):
    # engine=raster: the factory's raster engine, the same intensities as `glint render --engine raster`.
    out = client.render(engine="raster", **RENDER)
    cli = json.loads(run_cli("render", "--engine", "raster", "--model", "goes8", "--sun-dir", "1,0,0", "--obs-dir",
                             "0.8,0.6,0", "--resolution", "64", "--spp", "16").stdout)
    assert out["engine"] == cli["engine"] == "raster"
    assert out["bands"]["V"]["intensity_m2"] == cli["bands"]["V"]["intensity_m2"]
    assert out["bands"]["V"]["intensity_m2"] != client.render(**RENDER)["bands"]["V"]["intensity_m2"]  # not the path tracer
    # A debug view: the PNG `glint render --view` writes, byte for byte (one implementation).
    for view in ("overlay", "normals"):
        png = client.render(view=view, **RENDER)
        run_cli("render", "--model", "goes8", "--sun-dir", "1,0,0", "--obs-dir", "0.8,0.6,0", "--resolution", "64",
                "--spp", "16", "--view", view, "--out", str(tmp_path / f"{view}.png"))
        assert png == (tmp_path / f"{view}.png").read_bytes(), view
    s = small_scenario()
    assert client.render(view="parts", scenario=s).startswith(PNG)
    assert client.render(engine="raster", scenario=s)["engine"] == "raster"
    url = shared_server.url + "/v1/render"
    for params, field in (({"view": "bogus"}, "view"), ({"engine": "bogus"}, "engine"),
                          ({"engine": "pathtrace", "view": "wire"}, "view")):
        r = requests.post(url, json=RENDER, params=params)
        assert r.status_code == 400 and err(r)["field"] == field, params
        assert params[field] in err(r)["message"] or field == "view"
    r = requests.post(url, json=RENDER, params={"view": "wire"}, headers={"Accept": "image/x-exr"})
    assert r.status_code == 400 and err(r)["field"] == "view"
    # The engine's own settings check names the scenario's key (the raster engine has no Earthshine).
    lit = small_scenario()
    lit["render"]["earthshine"] = True
    r = requests.post(url, json={"scenario": lit}, params={"engine": "raster"})
    assert r.status_code == 400 and err(r)["field"] == "/scenario/render/earthshine"


def test_tables_match_cli(client, tmp_path):
    s = small_scenario()
    p = tmp_path / "s.json"
    p.write_text(json.dumps(s))
    assert client.geometry(s, "csv") == run_cli("geometry", "--scenario", str(p), "--format", "csv").stdout
    assert client.attitude(s, "csv") == run_cli("attitude", str(p), "--format", "csv").stdout
    assert client.geometry(s)["columns"][0] == "epoch_utc"
    assert len(client.attitude(s)["rows"]) == 13
    with pytest.raises(GlintError) as e:
        client.geometry(dict(s, observer={"site": "Atlantis"}))
    assert e.value.status == 400 and e.value.field.startswith("/observer")


def test_catalogue(shared_server, client):
    names = {m["name"] for m in client.models()}
    assert {"goes8", "boxwing", "sphere"} <= names
    cli = json.loads(run_cli("models", "show", "goes8", "--format", "json").stdout)
    assert client.model("goes8") == cli
    assert client.model_preview("goes8").startswith(PNG)
    # "a%2Fb" decodes to a/b: another path, no route.
    for name, status in (("no_such", 404), ("%2E%2E", 400), ("a%2Fb", 404), ("x" * 65, 400), (".hidden", 400)):
        r = requests.get(shared_server.url + "/v1/models/" + name)
        assert r.status_code == status, name
        err(r)
    assert set(client.bands()) >= {"V", "R", "B"}
    with open(os.path.join(ASSETS, "sites.json")) as f:
        assert client.sites() == json.load(f)


def test_unknown_route_and_method(shared_server):
    r = requests.get(shared_server.url + "/v2/nothing")
    assert r.status_code == 404 and err(r)["code"] == "unknown_route"
    r = requests.put(shared_server.url + "/v1/lightcurves", json={})
    assert r.status_code == 405 and r.headers["Allow"] == "POST"
