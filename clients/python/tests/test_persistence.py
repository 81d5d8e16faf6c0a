"""Restart loses nothing: SIGKILL mid-job, start again on the same --data-dir: the running job
is re-queued and completes, a queued one runs, earlier results are still served byte for byte.
SIGTERM exits 0 and re-queues what it had to stop."""
import signal
import time

import requests

from conftest import Server, small_scenario, wait_state
from glint_client import GlintClient

LONG = dict(duration_s=600, cadence_s=1, resolution=48, spp=8)  # a few seconds of work


def test_sigkill_mid_job(tmp_path):
    s = Server(tmp_path / "data", ["--workers", "1", "--job-threads", "1"]).start()
    c = GlintClient(s.url)
    first = c.submit(small_scenario(), wait=True)["job"]["id"]
    before_csv = c.lightcurve_csv(first)
    before_png = c.plot_png(first)
    running = c.submit(small_scenario(**LONG))["id"]
    queued = c.submit(small_scenario(duration_s=30))["id"]
    deadline = time.monotonic() + 60
    while c.job(running)["epochs_done"] < 5:
        assert time.monotonic() < deadline
        time.sleep(0.02)
    assert c.job(queued)["state"] == "queued"
    s.proc.send_signal(signal.SIGKILL)
    s.proc.wait(timeout=10)

    s2 = Server(tmp_path / "data", ["--workers", "1"]).start()
    try:
        c2 = GlintClient(s2.url)
        assert c2.lightcurve_csv(first) == before_csv and c2.plot_png(first) == before_png
        assert c2.job(running)["state"] in ("queued", "running")
        for jid, n in ((running, 601), (queued, 7)):
            j = wait_state(c2, jid, ("done", "failed", "cancelled"))
            assert j["state"] == "done", j
            assert len(c2.lightcurve(jid)["rows"]) == n
        assert "queued again" in s2.read_log()
    finally:
        s2.stop()


def test_sigterm_graceful(tmp_path):
    s = Server(tmp_path / "data", ["--workers", "1", "--job-threads", "1", "--grace-s", "0"]).start()
    c = GlintClient(s.url)
    jid = c.submit(small_scenario(**LONG))["id"]
    wait_state(c, jid, ("running",))
    assert s.stop(signal.SIGTERM, timeout=60) == 0
    s2 = Server(tmp_path / "data", ["--workers", "1"]).start()
    try:
        assert wait_state(GlintClient(s2.url), jid, ("done", "failed", "cancelled"))["state"] == "done"
    finally:
        s2.stop()


def test_sigterm_lets_running_job_finish(tmp_path):
    # Within the grace period a running job finishes (and is done after a restart).
    s = Server(tmp_path / "data", ["--workers", "1", "--job-threads", "1", "--grace-s", "30"]).start()
    c = GlintClient(s.url)
    jid = c.submit(small_scenario(duration_s=200, cadence_s=1, resolution=48, spp=8))["id"]
    wait_state(c, jid, ("running",))
    s.proc.send_signal(signal.SIGTERM)
    assert s.proc.wait(timeout=90) == 0
    s2 = Server(tmp_path / "data").start()
    try:
        assert GlintClient(s2.url).job(jid)["state"] == "done"  # it finished inside the grace period
    finally:
        s2.stop()
