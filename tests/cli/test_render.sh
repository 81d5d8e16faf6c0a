#!/usr/bin/env bash
# End-to-end test of `glint render`: the JSON output contract, the Lambertian-sphere phase law
# (I(45°) = 0.25192 m² for R = 1 m, ρ = 0.5, within 1%), image files, determinism of the
# printed numbers, and bad input (exit code 2 with the flag named).
set -u
GLINT="$1"
SRC="$2"
export GLINT_ASSETS="$SRC/assets"
fail=0
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }
PY=$(command -v python3 || true)

out=$("$GLINT" render --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1,1 --bands V,R --spp 8 --resolution 64 --seed 3) \
  || { echo "FAIL: render exited $?"; exit 1; }
for key in '"bands"' '"V"' '"R"' '"intensity_m2"' '"intensity_sigma_m2"' '"samples"' '"render_s"'; do
  check "output has $key" "grep -q '$key' <<<\"\$out\""
done
# jq-free number extraction: the first intensity_m2 value
I=$(grep -m1 '"intensity_m2"' <<<"$out" | sed 's/.*: \([-0-9.e]*\).*/\1/')
check "Lambert sphere at 45° within 1% of 0.251915 (got $I)" \
  "awk -v i=$I 'BEGIN { exit !(i > 0.251915 * 0.99 && i < 0.251915 * 1.01) }'"
out2=$("$GLINT" render --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1,1 --bands V,R --spp 8 --resolution 64 --seed 3 --threads 1)
check "same numbers with --threads 1" "[ \"\$(grep intensity <<<\"\$out\")\" = \"\$(grep intensity <<<\"\$out2\")\" ]"

"$GLINT" render --model builtin:vgroove --sun-dir 0,0.2,1 --obs-dir 0.3,1,1 --bands V,R,B --spp 4 --resolution 32 \
  --out "$TMP/g.exr" --variance >/dev/null
check "EXR per band and variance images" "[ -s $TMP/g.V.exr ] && [ -s $TMP/g.R.exr ] && [ -s $TMP/g.V.var.exr ] && [ -s $TMP/g.spp.exr ]"
"$GLINT" render --model builtin:plate --sun-dir 0,0.5,1 --obs-dir 0.3,0,1 --spp 4 --resolution 32 --out "$TMP/p.png" >/dev/null
check "PNG written" "[ -s $TMP/p.png ] && head -c 8 $TMP/p.png | grep -q PNG"

g1=$("$GLINT" render --model goes8 --sun-dir 0.3,-0.5,0.8 --obs-dir 0.1,-0.2,1 --spp 4 --resolution 32) \
  && check "renders the goes8 descriptor" "grep -q '\"intensity_m2\"' <<<\"\$g1\""
g2=$("$GLINT" render --model goes8 --sun-dir 0.3,-0.5,0.8 --obs-dir 0.1,-0.2,1 --spp 4 --resolution 32 --articulation theta_sa=100)
check "--articulation changes the result" "[ \"\$(grep -m1 intensity_m2 <<<\"\$g1\")\" != \"\$(grep -m1 intensity_m2 <<<\"\$g2\")\" ]"

# Zero phase (observer along the Sun) is legitimate: a Lambertian sphere (R = 1 m, ρ = 0.5) has
# I(α) = (2ρR²/3π)[sin α + (π − α) cos α], so I(0) = 2ρR²/3 = 0.333333 m².
z=$("$GLINT" render --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,0,2 --spp 8 --resolution 64) \
  || { echo "FAIL: zero-phase render exited $?"; fail=1; }
Z=$(grep -m1 '"intensity_m2"' <<<"$z" | sed 's/.*: \([-0-9.e]*\).*/\1/')
check "Lambert sphere at 0° phase within 1% of 2ρR²/3 = 0.333333 (got $Z)" \
  "awk -v i=$Z 'BEGIN { exit !(i > 0.333333 * 0.99 && i < 0.333333 * 1.01) }'"
za=$("$GLINT" render --model builtin:plate --sun-dir 0,0,1 --obs-dir 0,0,-1 --spp 4 --resolution 16)
check "180° phase (anti-parallel) renders" "grep -q '\"intensity_m2\"' <<<\"\$za\""

# Raster engine: the Lambert sphere's closed form, every debug view as a PNG, scenario mode.
rs=$("$GLINT" render --engine raster --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1,1 --resolution 128)
RI=$(grep -m1 '"intensity_m2"' <<<"$rs" | sed 's/.*: \([-0-9.e]*\).*/\1/')
check "raster Lambert sphere at 45° within 1% of 0.251915 (got $RI)" \
  "awk -v i=$RI 'BEGIN { exit !(i > 0.251915 * 0.99 && i < 0.251915 * 1.01) }'"
for v in shaded normals parts wire overlay; do
  "$GLINT" render --model goes8 --sun-dir 0.3,-0.5,0.8 --obs-dir 0.4,-0.9,0.3 --view $v --resolution 96 \
    --out "$TMP/v_$v.png" >/dev/null
  check "view $v written as PNG" "[ -s $TMP/v_$v.png ] && head -c 8 $TMP/v_$v.png | grep -q PNG"
done
"$GLINT" render --scenario "$SRC/assets/scenarios/demo.json" --engine raster --view overlay --out "$TMP/sc.png" >/dev/null
check "scenario overlay view" "[ -s $TMP/sc.png ]"

# --scenario --epoch: the view the light curve has at that epoch. The tumbling attitude's
# initial state stays at start_utc (it once moved to --epoch, so every epoch showed the first
# attitude): the body-frame Sun and observer directions must equal simulate's row there.
if [ -n "$PY" ]; then
  "$PY" - "$SRC/assets/scenarios/demo.json" "$TMP/short.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["time"].update(duration_s=600, cadence_s=300)
d["render"].update(spp=2, resolution=16)
json.dump(d, open(sys.argv[2], "w"))
PYEOF
  "$GLINT" simulate "$TMP/short.json" --out "$TMP/short_sim" >/dev/null 2>&1
  "$GLINT" render --scenario "$TMP/short.json" --epoch 2005-04-20T05:10:00Z --engine raster >"$TMP/ep.json"
  cat >"$TMP/same_view.py" <<'PYEOF'
import csv, json, sys
r = json.load(open(sys.argv[2]))
row = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))[2]
assert row["epoch_utc"].startswith("2005-04-20T05:10:00") and r["epoch_utc"].startswith("2005-04-20T05:10:00")
for k in ("sun", "obs"):
    v = [float(row[k + "_dir_body_" + c]) for c in "xyz"]
    assert max(abs(a - b) for a, b in zip(v, r[k + "_dir_body"])) < 1e-9, (k, v, r[k + "_dir_body"])
PYEOF
  check "render --epoch = simulate's view at that epoch" "\"$PY\" $TMP/same_view.py $TMP/short_sim/lightcurve.csv $TMP/ep.json"
  for e in 2005-04-20T04:00:00Z 2095-04-20T05:00:00Z; do  # before start_utc; far past the end
    bad_epoch=$("$GLINT" render --scenario "$TMP/short.json" --epoch $e 2>&1 >/dev/null; echo "rc=$?")
    check "render --epoch $e outside the timeline → exit 2 naming --epoch" "grep -q 'rc=2' <<<\"\$bad_epoch\" && grep -q -- '--epoch' <<<\"\$bad_epoch\""
  done
fi

bad() {  # name, expected flag in message, args...
  local name="$1" flag="$2"; shift 2
  "$GLINT" render "$@" >/dev/null 2>"$TMP/err"; local rc=$?
  check "$name → exit 2 naming $flag" "[ $rc -eq 2 ] && grep -q -- '$flag' $TMP/err"
}
base=(--model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1,1 --resolution 16 --spp 2)
bad "zero sun direction" --sun-dir --model builtin:sphere --sun-dir 0,0,0 --obs-dir 0,1,1
bad "malformed direction" --obs-dir --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1
bad "unknown band" --bands "${base[@]}" --bands V,Q
bad "zero resolution" --resolution "${base[@]}" --resolution 0
bad "zero spp" --spp "${base[@]}" --spp 0
bad "spp below 2" --spp "${base[@]}" --spp 1
bad "negative target noise" --target-noise "${base[@]}" --target-noise -1
bad "unknown model" --model --model builtin:teapot --sun-dir 0,0,1 --obs-dir 0,1,1
bad "unknown joint" --articulation --model goes8 --sun-dir 0,0,1 --obs-dir 0,1,1 --articulation nojoint=3
bad "unknown model descriptor" --model --model teapot --sun-dir 0,0,1 --obs-dir 0,1,1
bad "unknown engine" --engine "${base[@]}" --engine raster9
bad "max depth above the table's range" --max-depth "${base[@]}" --max-depth 1000000
bad "resolution above the table's range" --resolution "${base[@]}" --resolution 16385
bad "bad image extension" --out "${base[@]}" --out "$TMP/x.jpg"
bad "unknown view" --view "${base[@]}" --view xray --out "$TMP/x.png"
bad "view without --out" --out "${base[@]}" --view shaded
bad "view with the path tracer" --view "${base[@]}" --engine pathtrace --view shaded --out "$TMP/x.png"
bad "raster with Earthshine" --earthshine "${base[@]}" --engine raster --earthshine --earth-dir 0,1,0 --earth-distance-m 4e7
exit $fail
