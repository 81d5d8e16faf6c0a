"""Token, traversal, oversized bodies, file references in scenarios, slow-loris clients, CORS,
loopback default."""
import json
import socket
import time

import requests

from conftest import small_scenario
from glint_client import GlintClient

RENDER = {"model": "sphere", "sun_dir_body": [1, 0, 0], "obs_dir_body": [0.8, 0.6, 0], "resolution": 16, "spp": 4}


def test_token(make_server):
    s = make_server(env={"GLINT_API_TOKEN": "s3cret-token"})
    assert "s3cret-token" not in s.read_log() and '"host":"127.0.0.1"' in s.read_log()
    for headers in ({}, {"Authorization": "Bearer wrong"}, {"Authorization": "Bearer s3cret-token2"},
                    {"Authorization": "s3cret-token"}, {"Authorization": "Bearer s3cret-toke"}):
        for path in ("/v1/models", "/metrics", "/v1/openapi.json", "/v1/jobs/" + "0" * 32):
            r = requests.get(s.url + path, headers=headers)
            assert r.status_code == 401, (headers, path)
            assert r.headers["WWW-Authenticate"] == "Bearer" and r.json()["error"]["code"] == "unauthorized"
    assert requests.post(s.url + "/v1/render", json=RENDER).status_code == 401
    assert requests.get(s.url + "/healthz").status_code == 200 and requests.get(s.url + "/readyz").status_code == 200
    c = GlintClient(s.url, token="s3cret-token")
    assert c.models() and c.render(**RENDER)["bands"]["V"]["intensity_m2"] > 0


def test_traversal(make_server):
    s = make_server()
    jid = GlintClient(s.url).submit(small_scenario(), wait=True)["job"]["id"]
    for path in (f"/v1/lightcurves/{jid}/frames/%2E%2E%2F%2E%2E%2Fjobs.sqlite", f"/v1/lightcurves/{jid}/frames/%2E%2E",
                 "/v1/jobs/%2E%2E%2Fjobs.sqlite", "/v1/lightcurves/..%2F..%2Fetc%2Fpasswd",
                 "/v1/models/%2E%2E%2F%2E%2E%2Fsites.json", "/v1/models/%2Fetc%2Fpasswd/preview.png"):
        r = requests.get(s.url + path)
        assert r.status_code in (400, 404), path
        assert "error" in r.json() and b"SQLite" not in r.content and b"root:" not in r.content
    r = requests.post(s.url + "/v1/render", json=dict(RENDER, model="../../etc/passwd"))
    assert r.status_code == 400 and r.json()["error"]["field"] == "/model"


def test_file_references_refused(make_server):
    s = make_server()
    tab = small_scenario()
    tab["attitude"] = {"model": "tabulated", "file": "/etc/passwd"}
    r = requests.post(s.url + "/v1/lightcurves", json=tab)
    assert r.status_code == 400 and r.json()["error"] == {
        "code": "file_reference_refused", "field": "/attitude/file",
        "message": r.json()["error"]["message"]}
    mesh = small_scenario()
    mesh["object"] = {"model": "goes8", "mesh_file": "../../secret.obj"}
    for path, body, field in (("/v1/lightcurves", mesh, "/object/mesh_file"), ("/v1/geometry", tab, "/attitude/file"),
                              ("/v1/attitude", tab, "/attitude/file"),
                              ("/v1/render", {"scenario": tab}, "/scenario/attitude/file")):
        r = requests.post(s.url + path, json=body)
        assert r.status_code == 400, path
        assert r.json()["error"]["code"] == "file_reference_refused" and r.json()["error"]["field"] == field


def test_body_limit(make_server):
    s = make_server(["--max-body-bytes", "2048"])
    r = requests.post(s.url + "/v1/lightcurves", data=b" " * 2049)
    assert r.status_code == 413 and r.json()["error"]["code"] == "body_too_large"
    r = requests.post(s.url + "/v1/lightcurves", data=b" " * 2048)  # at the limit: read, then invalid JSON
    assert r.status_code == 400 and r.json()["error"]["code"] == "missing_body" or r.json()["error"]["code"] == "invalid_json"

    def chunks():  # no Content-Length: the limit applies while reading
        for _ in range(64):
            yield b" " * 1024

    r = requests.post(s.url + "/v1/render", data=chunks())
    assert r.status_code == 413
    assert requests.get(s.url + "/healthz").status_code == 200


def test_slow_loris(make_server):
    s = make_server()
    socks = []
    try:
        for i in range(64):
            k = socket.create_connection(("127.0.0.1", s.port), timeout=5)
            if i % 2:
                k.sendall(b"POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n{\"model\":")
            else:
                k.sendall(b"GET /v1/models HTTP/1.1\r\nHost: x\r\nX-Slow: ")
            socks.append(k)
        t0 = time.monotonic()
        for _ in range(5):
            assert requests.get(s.url + "/v1/bands", timeout=10).status_code == 200
            assert requests.post(s.url + "/v1/render", json=RENDER, timeout=10).status_code == 200
        elapsed = time.monotonic() - t0
        assert elapsed < 10, f"normal requests took {elapsed:.1f} s beside 64 slow clients"
    finally:
        for k in socks:
            k.close()
    assert requests.get(s.url + "/healthz", timeout=5).status_code == 200


def test_cors(make_server):
    s = make_server()
    r = requests.get(s.url + "/v1/bands", headers={"Origin": "https://evil.example"})
    assert "Access-Control-Allow-Origin" not in r.headers
    r = requests.options(s.url + "/v1/bands", headers={"Origin": "https://evil.example"})
    assert not any(h.lower().startswith("access-control-") for h in r.headers)
    s2 = make_server(["--cors-origin", "https://app.example"])
    r = requests.get(s2.url + "/v1/bands", headers={"Origin": "https://app.example"})
    assert r.headers["Access-Control-Allow-Origin"] == "https://app.example"
    r = requests.options(s2.url + "/v1/render", headers={"Origin": "https://app.example"})
    assert r.status_code == 204 and "POST" in r.headers["Access-Control-Allow-Methods"]
