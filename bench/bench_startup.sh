#!/usr/bin/env bash
# Start-up time of the glint binary: `glint --version` N times (default 50), prints the median
# and the spread in ms, the same for /bin/true (the floor of this way of measuring: a Python
# subprocess start), and the number of shared libraries each loads. The two are interleaved
# run by run so machine load affects both alike.
#   bench/bench_startup.sh [path/to/glint] [runs]
set -euo pipefail
bin=${1:-build/bin/glint}
runs=${2:-50}
[ -x "$bin" ] || { echo "no executable $bin (build the glint target first)"; exit 1; }
"$bin" --version >/dev/null  # warm the page cache
python3 - "$bin" "$runs" <<'PY'
import statistics, subprocess, sys, time
binary, runs = sys.argv[1], int(sys.argv[2])
cmds = {"glint --version": [binary, "--version"], "/bin/true (floor)": ["/bin/true"]}
ms = {k: [] for k in cmds}
for _ in range(runs):
    for k, c in cmds.items():
        t0 = time.perf_counter()
        subprocess.run(c, stdout=subprocess.DEVNULL, check=True)
        ms[k].append((time.perf_counter() - t0) * 1e3)
for k, v in ms.items():
    v.sort()
    q = lambda p: v[min(len(v) - 1, int(p * len(v)))]
    print(f"{k}: median {statistics.median(v):.1f} ms over {runs} runs "
          f"(10% {q(0.1):.1f}, 90% {q(0.9):.1f}, min {v[0]:.1f})")
PY
# Libraries the dynamic loader maps (LD_TRACE: no code runs), minus the vDSO.
n=$(LD_TRACE_LOADED_OBJECTS=1 "$bin" | grep -vc 'linux-vdso')
t=$(LD_TRACE_LOADED_OBJECTS=1 /bin/true | grep -vc 'linux-vdso')
echo "shared libraries loaded: glint $n, /bin/true $t"
