"""No Docker engine here: check what the image would run. Its CMD is `glint serve` on 0.0.0.0,
the flags it passes are accepted, and the same command line (host swapped to loopback, a free
port) starts a service that answers; GLINT_ASSETS points inside the copied tree."""
import json
import os
import re
import subprocess
import time

import requests

from conftest import GLINT_BIN, GLINT_SRC, free_port


def dockerfile():
    with open(os.path.join(GLINT_SRC, "docker", "Dockerfile")) as f:
        return f.read()


def test_entry_point_starts_service(tmp_path):
    text = dockerfile()
    cmd = json.loads(re.search(r"^CMD (\[.*\])$", text, re.M).group(1))
    workdir = re.search(r"^WORKDIR (\S+)$", text, re.M).group(1)
    assets = re.search(r"^ENV GLINT_ASSETS=(\S+)$", text, re.M).group(1)
    assert cmd[0] == workdir + "/build/bin/glint" and cmd[1] == "serve"
    assert assets == workdir + "/assets" and os.path.isdir(os.path.join(GLINT_SRC, "assets"))
    assert re.search(r"^EXPOSE (\d+)$", text, re.M).group(1) == cmd[cmd.index("--port") + 1]
    args = cmd[1:]
    args[args.index("--host") + 1] = "127.0.0.1"  # tests stay on loopback
    port = free_port()
    args[args.index("--port") + 1] = str(port)
    env = dict(os.environ, GLINT_ASSETS=os.path.join(GLINT_SRC, "assets"), GLINT_DATA_DIR=str(tmp_path / "data"))
    env.pop("GLINT_API_TOKEN", None)
    p = subprocess.Popen([GLINT_BIN] + args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 30
        while True:
            assert p.poll() is None, p.stdout.read()
            try:
                if requests.get(f"http://127.0.0.1:{port}/readyz", timeout=1).status_code == 200:
                    break
            except requests.RequestException:
                pass
            assert time.monotonic() < deadline
            time.sleep(0.05)
        assert requests.get(f"http://127.0.0.1:{port}/v1/models", timeout=10).json()["models"]
    finally:
        p.terminate()
        assert p.wait(timeout=60) == 0


def test_serve_help_documents_flags():
    out = subprocess.run([GLINT_BIN, "serve", "--help"], capture_output=True, text=True, timeout=30).stdout
    for flag in ("--host", "--port", "--data-dir", "--workers", "--queue", "--max-body-bytes", "--max-work-samples",
                 "--job-timeout-s", "--grace-s", "--retention-hours", "--cors-origin", "GLINT_API_TOKEN", "GLINT_PORT"):
        assert flag in out, flag
