#!/usr/bin/env bash
# glint survey: a 12-curve survey run as one process, as 3 shards + merge, and interrupted
# (SIGINT, then SIGKILL as a crash) and resumed — all byte-identical; bad survey files exit 2.
set -euo pipefail
glint="$1"; src="$2"
survey="$src/tests/cli/survey/small_survey.json"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$glint" -q survey "$survey" --out "$tmp/one" --keep curves --threads 2
[ "$(ls "$tmp/one/curves"/*.json | wc -l)" -eq 12 ] || { echo "expected 12 curve records"; exit 1; }
for f in survey.csv survey.json histogram_dominant.csv histogram_dominant.png histogram_second.csv histogram_second.png; do
  [ -s "$tmp/one/$f" ] || { echo "missing $f"; exit 1; }
done
[ "$(wc -l < "$tmp/one/survey.csv")" -eq 13 ] || { echo "survey.csv should have 12 rows"; exit 1; }
# Render quality per curve, recomputed from the written light curves (mag σ = 2.5/ln 10 · σ_I/I):
# the median σ of the magnitudes and the epochs measured to worse than 1%.
python3 - "$tmp/one" <<'PY' || { echo "render-quality fields disagree with the light curves"; exit 1; }
import csv, glob, json, math, os, sys
k = 2.5 / math.log(10)
files = sorted(glob.glob(os.path.join(sys.argv[1], "curves", "curve_*.csv")))
assert len(files) == 12
rows = {r["curve"]: r for r in csv.DictReader(open(os.path.join(sys.argv[1], "survey.csv")))}
for f in files:
    rec = json.load(open(f[:-4] + ".json"))
    sig = sorted(float(r["mag_V_sigma"]) for r in csv.DictReader(open(f)) if r["mag_V_sigma"])
    assert rec["epochs_noise_over_1pct"] == sum(s > 0.01 * k for s in sig), f
    assert abs(rec["mag_sigma_median"] - sig[len(sig) // 2]) <= 1e-12 * sig[len(sig) // 2], f
    row = rows[str(rec["curve"])]
    assert int(row["epochs_noise_over_1pct"]) == rec["epochs_noise_over_1pct"], f
PY

# Three shards (one worker each), merged into a fresh folder.
for i in 0 1 2; do "$glint" -q survey "$survey" --out "$tmp/shard$i" --keep curves --shard "$i/3" --threads 1; done
[ ! -e "$tmp/shard0/survey.csv" ] || { echo "a shard must not write the summary"; exit 1; }
"$glint" -q survey merge "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" --out "$tmp/merged"
diff -r "$tmp/one" "$tmp/merged" || { echo "merged shards differ from the one-process run"; exit 1; }

# A merge with a shard missing names the absent curve.
set +e
"$glint" -q survey merge "$tmp/shard0" "$tmp/shard1" --out "$tmp/partial" 2> "$tmp/err"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "curve 2 is in none" "$tmp/err" || { echo "incomplete merge: rc $rc"; cat "$tmp/err"; exit 1; }

# Interrupt once with SIGINT and once with SIGKILL (a crash), then resume.
interrupt() {  # $1 signal, $2 folder
  "$glint" -q survey "$survey" --out "$2" --keep curves --threads 1 & pid=$!
  for _ in $(seq 1 400); do
    n=$(ls "$2/curves" 2>/dev/null | grep -c '\.json$' || true)
    [ "$n" -ge 2 ] && break
    sleep 0.02
  done
  kill -"$1" "$pid" 2>/dev/null || true
  set +e; wait "$pid"; rc=$?; set -e
  echo "$rc"
}
rc=$(interrupt INT "$tmp/int")
n=$(ls "$tmp/int/curves" | grep -c '\.json$' || true)
if [ "$n" -lt 12 ]; then
  [ "$rc" -eq 130 ] || { echo "SIGINT: expected exit 130, got $rc"; exit 1; }
  [ ! -e "$tmp/int/survey.csv" ] || { echo "interrupted run wrote a summary"; exit 1; }
  set +e; "$glint" -q survey "$survey" --out "$tmp/int" --keep curves 2> "$tmp/err"; rc=$?; set -e
  [ "$rc" -eq 2 ] && grep -q -- "--resume" "$tmp/err" || { echo "rerun without --resume must refuse (rc $rc)"; exit 1; }
else
  echo "note: the run finished before SIGINT arrived"
fi
"$glint" -q survey "$survey" --out "$tmp/int" --keep curves --resume
diff -r "$tmp/one" "$tmp/int" || { echo "SIGINT + resume differs"; exit 1; }

interrupt KILL "$tmp/crash" > /dev/null
"$glint" -q survey "$survey" --out "$tmp/crash" --keep curves --resume
diff -r "$tmp/one" "$tmp/crash" || { echo "crash + resume differs"; exit 1; }

# Resuming into a folder of another survey is refused.
sed 's/"seed": 5/"seed": 6/' "$survey" > "$tmp/other.json"
sed -i "s|\"base\": {|\"base\": {|" "$tmp/other.json"
set +e; "$glint" -q survey "$tmp/other.json" --out "$tmp/one" --resume 2> "$tmp/err"; rc=$?; set -e
[ "$rc" -eq 2 ] && grep -q "different survey" "$tmp/err" || { echo "resume of another survey: rc $rc"; cat "$tmp/err"; exit 1; }

# Rewording the prose (name, description) of a survey is not another survey: an interrupted
# run resumes under the new wording, its curves identical to the one-process run's.
python3 - "$survey" "$tmp/reworded.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "reworded"; s["description"] = "other prose"; s["base"]["description"] = "other prose"
json.dump(s, open(sys.argv[2], "w"))
PY
interrupt KILL "$tmp/reword" > /dev/null
"$glint" -q survey "$tmp/reworded.json" --out "$tmp/reword" --keep curves --resume
diff -r "$tmp/one/curves" "$tmp/reword/curves" || { echo "reworded resume: curves differ"; exit 1; }
diff "$tmp/one/survey.csv" "$tmp/reword/survey.csv" || { echo "reworded resume: survey.csv differs"; exit 1; }

# Bad survey files: exit 2 naming the JSON pointer.
check_bad() {  # $1 file content, $2 expected text in the error
  echo "$1" > "$tmp/bad.json"
  set +e; "$glint" -q survey "$tmp/bad.json" --out "$tmp/bad_out" 2> "$tmp/err"; rc=$?; set -e
  [ "$rc" -eq 2 ] || { echo "bad survey: expected exit 2, got $rc for $1"; cat "$tmp/err"; exit 1; }
  grep -qF -- "$2" "$tmp/err" || { echo "error should mention '$2':"; cat "$tmp/err"; exit 1; }
  set +e; "$glint" validate "$tmp/bad.json" > /dev/null 2> "$tmp/err"; rc=$?; set -e
  [ "$rc" -eq 2 ] || { echo "validate: expected exit 2, got $rc"; exit 1; }
}
base=$(python3 -c "import json;print(json.dumps(json.load(open('$survey'))['base']))")
check_bad '{"schema": "glint.survey/2", "base": {}}' '/schema'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"variations\": [{\"parameter\": \"spin\", \"values\": [1]}]}" '/variations/0/parameter'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"variations\": [{\"parameter\": \"p_phi_s\", \"values\": [-3]}]}" '/variations/0/values/0'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"variations\": [{\"parameter\": \"pole\", \"fibonacci\": {\"count\": 4}, \"extra\": 1}]}" '/variations/0/extra'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"combine\": \"zip\", \"variations\": [{\"parameter\": \"pole\", \"fibonacci\": {\"count\": 4}}, {\"parameter\": \"p_phi_s\", \"values\": [300]}]}" '/variations/1'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"analysis\": {\"band\": \"R\"}}" '/analysis/band'
check_bad '{"schema": "glint.survey/1", "base": {"schema": "glint.scenario/1"}}' '/base/'
check_bad '{"schema": "glint.survey/1", "base": "no_such_scenario.json"}' 'no_such_scenario.json'
check_bad "{\"schema\": \"glint.survey/1\", \"base\": $base, \"variations\": [{\"parameter\": \"site\", \"values\": [\"atlantis\"]}]}" 'curve 0'
check_bad '{"schema": "glint.survey/1", ' 'not valid JSON'
"$glint" validate "$survey" "$src/assets/surveys/goes8_fig6_4.json" > "$tmp/out"
grep -q "400 curves" "$tmp/out" || { echo "validate should report the curve count"; cat "$tmp/out"; exit 1; }
echo "test_survey: ok"
