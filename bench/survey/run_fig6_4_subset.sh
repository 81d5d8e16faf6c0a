#!/usr/bin/env bash
# The documented subset of the Fig. 6.4 survey that fits this shared 2-core machine
# (docs/surveys.md): the poles of a 40-point Fibonacci lattice instead of 400, and the
# renderer's suggested light-curve budget (16 -> 4 spp pilot, still adaptive to a 1% reported
# sigma) instead of the committed 16-spp pilot, and a 30 s instead of 10 s cadence. Everything else as assets/surveys/goes8_fig6_4.json.
# Usage: bench/survey/run_fig6_4_subset.sh build/bin/glint OUT_DIR [POLES] [PILOT_SPP] [CADENCE_S]
set -euo pipefail
glint="$1"; out="$2"; poles="${3:-40}"; pilot="${4:-4}"; cadence="${5:-30}"
here="$(cd "$(dirname "$0")/../.." && pwd)"
derived="$out.survey.json"
python3 - "$here/assets/surveys/goes8_fig6_4.json" "$derived" "$poles" "$pilot" "$cadence" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] += f" (subset: {sys.argv[3]} poles, pilot {sys.argv[4]} spp, cadence {sys.argv[5]} s)"
s["base"]["time"]["cadence_s"] = float(sys.argv[5])
s["variations"][0]["fibonacci"]["count"] = int(sys.argv[3])
s["base"]["render"]["spp"] = int(sys.argv[4])
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY
/usr/bin/time -v "$glint" survey "$derived" --out "$out" --keep curves --resume 2> >(tee "$out.log" >&2)
