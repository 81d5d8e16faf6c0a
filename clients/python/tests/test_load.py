"""A burst of 200 small renders at concurrency 16: every answer is 200 with the same bytes as a
lone render (renders are deterministic) or 429 with Retry-After; the process survives and its
resident memory stays bounded; a job cancelled during the burst stops."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import requests

from conftest import small_scenario
from glint_client import GlintClient

RENDER = {"model": "goes8", "sun_dir_body": [1, 0, 0], "obs_dir_body": [0.8, 0.6, 0], "resolution": 64, "spp": 16}
RSS_LIMIT_KIB = 1024 * 1024  # 1 GiB: the server holds at most slots + queue renders of a few MB each


def test_burst_and_cancel(make_server):
    s = make_server(["--render-slots", "2", "--render-queue", "6", "--workers", "1", "--job-threads", "1"])
    c = GlintClient(s.url)
    reference = requests.post(s.url + "/v1/render", json=RENDER).json()["bands"]
    long_job = c.submit(small_scenario(duration_s=3000, cadence_s=1, resolution=64, spp=16))["id"]
    rss = [s.rss_kib()]
    stop = threading.Event()

    def sample():
        while not stop.is_set():
            rss.append(s.rss_kib())
            time.sleep(0.05)

    sampler = threading.Thread(target=sample)
    sampler.start()

    def one(i):
        if i == 100:  # cancel in the middle of the burst
            return ("cancel", requests.delete(f"{s.url}/v1/jobs/{long_job}", timeout=60).status_code, None)
        r = requests.post(s.url + "/v1/render", json=RENDER, timeout=120)
        return ("render", r.status_code, r)

    try:
        with ThreadPoolExecutor(16) as pool:
            results = list(pool.map(one, range(201)))
    finally:
        stop.set()
        sampler.join()
    codes = {}
    for kind, status, r in results:
        codes[(kind, status)] = codes.get((kind, status), 0) + 1
        if kind == "render":
            assert status in (200, 429), status
            if status == 200:
                assert r.json()["bands"] == reference
            else:
                assert int(r.headers["Retry-After"]) >= 1 and r.json()["error"]["code"] == "busy"
    assert codes.get(("render", 200), 0) > 0
    assert codes.get(("cancel", 200), 0) + codes.get(("cancel", 202), 0) == 1, codes
    deadline = time.monotonic() + 30
    while c.job(long_job)["state"] != "cancelled":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    assert s.proc.poll() is None and c.health()["status"] == "ok"
    print(f"burst: {codes}; RSS start {rss[0] / 1024:.0f} MiB, max {max(rss) / 1024:.0f} MiB")
    assert max(rss) < RSS_LIMIT_KIB
    m = c.metrics()
    assert 'route="/v1/render",status="200"' in m
