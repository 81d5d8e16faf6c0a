#!/usr/bin/env bash
# Start-up time of the glint binary: `glint --version` N times (default 50), prints the median
# and the spread in ms, and the number of shared libraries the binary loads.
#   bench/bench_startup.sh [path/to/glint] [runs]
set -euo pipefail
bin=${1:-build/bin/glint}
runs=${2:-50}
[ -x "$bin" ] || { echo "no executable $bin (build the glint target first)"; exit 1; }
"$bin" --version >/dev/null  # warm the page cache
python3 - "$bin" "$runs" <<'PY'
import statistics, subprocess, sys, time
binary, runs = sys.argv[1], int(sys.argv[2])
ms = []
for _ in range(runs):
    t0 = time.perf_counter()
    subprocess.run([binary, "--version"], stdout=subprocess.DEVNULL, check=True)
    ms.append((time.perf_counter() - t0) * 1e3)
ms.sort()
q = lambda p: ms[min(len(ms) - 1, int(p * len(ms)))]
print(f"glint --version: median {statistics.median(ms):.1f} ms over {runs} runs "
      f"(10% {q(0.1):.1f}, 90% {q(0.9):.1f}, min {ms[0]:.1f})")
PY
# Libraries the dynamic loader maps (LD_TRACE: no code runs), minus the vDSO.
n=$(LD_TRACE_LOADED_OBJECTS=1 "$bin" | grep -vc 'linux-vdso')
echo "shared libraries loaded: $n"
