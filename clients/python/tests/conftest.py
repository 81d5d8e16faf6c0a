"""Starts real `glint serve` processes on loopback for the tests (127.0.0.1, free ports).

GLINT_BIN (the built glint) and GLINT_SRC (the source tree) come from CTest
(clients/python/run_tests.sh). Every wait below is bounded and ends by itself.
"""
import copy
import json
import os
import signal
import socket
import subprocess
import time

import pytest
import requests

GLINT_BIN = os.environ.get("GLINT_BIN", "glint")
GLINT_SRC = os.environ.get("GLINT_SRC", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
ASSETS = os.path.join(GLINT_SRC, "assets")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, data_dir, args=(), env=None):
        self.data_dir = str(data_dir)
        self.args = list(args)
        self.env = dict(os.environ)
        self.env.pop("GLINT_API_TOKEN", None)
        self.env.update(env or {})
        self.proc = None
        self.port = None
        self.log_path = os.path.join(self.data_dir + "-logs", "serve.log")
        os.makedirs(os.path.dirname(self.log_path), exist_ok=True)

    @property
    def url(self):
        return f"http://127.0.0.1:{self.port}"

    def start(self, timeout=30):
        self.port = free_port()
        cmd = [GLINT_BIN, "--assets", ASSETS, "serve", "--port", str(self.port), "--data-dir", self.data_dir] + self.args
        self.log = open(self.log_path, "a")
        self.proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, env=self.env)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"glint serve exited {self.proc.returncode}: {self.read_log()}")
            try:
                if requests.get(self.url + "/healthz", timeout=1).status_code == 200:
                    return self
            except requests.RequestException:
                pass
            time.sleep(0.05)
        raise RuntimeError("glint serve did not answer /healthz in time: " + self.read_log())

    def read_log(self):
        try:
            with open(self.log_path) as f:
                return f.read()
        except OSError:
            return ""

    def stop(self, sig=signal.SIGTERM, timeout=60):
        if self.proc is None or self.proc.poll() is not None:
            return self.proc.returncode if self.proc else None
        self.proc.send_signal(sig)
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=10)
        self.log.close()
        return self.proc.returncode

    def rss_kib(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return 0


@pytest.fixture
def make_server(tmp_path):
    servers = []

    def make(args=(), env=None, data_dir=None):
        s = Server(data_dir or tmp_path / f"data{len(servers)}", args, env)
        servers.append(s)
        return s.start()

    yield make
    for s in servers:
        s.stop()


@pytest.fixture(scope="module")
def shared_server(tmp_path_factory):
    s = Server(tmp_path_factory.mktemp("shared") / "data", ["--workers", "1", "--wait-s", "60"]).start()
    yield s
    s.stop()


def load_scenario(name="demo.json"):
    with open(os.path.join(ASSETS, "scenarios", name)) as f:
        return json.load(f)


def small_scenario(duration_s=60, cadence_s=5, resolution=32, spp=4, **outputs):
    """The demo (GOES 8 tumbling, MRO) shortened: a job of a fraction of a second."""
    s = copy.deepcopy(load_scenario())
    s["time"] = {"start_utc": "2005-04-20T05:00:00Z", "duration_s": duration_s, "cadence_s": cadence_s}
    s["render"].update({"resolution": resolution, "spp": spp})
    if outputs:
        s["outputs"] = outputs
    return s


def wait_state(c, jid, states, timeout=120):
    """Poll job `jid` through client `c` until its state is one of `states`."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        j = c.job(jid)
        if j["state"] in states:
            return j
        time.sleep(0.05)
    raise AssertionError(f"job {jid} not in {states} after {timeout} s: {c.job(jid)}")


def run_cli(*args, check=True):
    p = subprocess.run([GLINT_BIN, "--quiet", "--assets", ASSETS] + list(args), capture_output=True, text=True, timeout=300)
    if check and p.returncode != 0:
        raise AssertionError(f"glint {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def small_survey(curves=3, duration_s=600):
    """tests/cli/survey/small_survey.json cut down: `curves` poles, a fraction of a second each."""
    with open(os.path.join(GLINT_SRC, "tests", "cli", "survey", "small_survey.json")) as f:
        s = json.load(f)
    s["variations"] = [{"parameter": "pole", "fibonacci": {"count": curves}}]
    s["base"]["time"]["duration_s"] = duration_s
    return s
