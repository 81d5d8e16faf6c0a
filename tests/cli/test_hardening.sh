#!/usr/bin/env bash
# End-to-end regression tests of issue #11 (hostile inputs): each case names the item it guards.
# Expected exit classes: 2 bad input (message names the field), 3 computation/IO failure, never 4.
set -u
glint=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); src=$2
here="$src/tests/cli"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
minimal="$here/valid/minimal.json"

# expect RC NEEDLE -- CMD...: exit code RC and NEEDLE in the combined output.
expect() {
  local rc=$1 needle=$2; shift 3
  n=$((n+1))
  local out; out=$("$@" 2>&1); local got=$?
  if [ "$got" -ne "$rc" ]; then echo "FAIL [$*]: exit $got, expected $rc: ${out:0:400}"; fail=$((fail+1)); return; fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" <<<"$out"; then echo "FAIL [$*]: output lacks '$needle': ${out:0:400}"; fail=$((fail+1)); fi
}
# variant NAME PYTHON-EXPR: writes $tmp/NAME.json = minimal.json changed by the expression on d.
variant() {
  python3 - "$minimal" "$tmp/$1.json" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"))
PY
}

# 1. Deep nesting: refused at parse time (no crash), naming the pointer.
python3 -c "
import json; d=json.load(open('$minimal')); s=json.dumps(d)
s=s.replace('\"attitude\": {', '\"attitude\": {\"x\": ' + '['*60000 + ']'*60000 + ', ', 1)
open('$tmp/deep.json','w').write(s)
open('$tmp/deep_top.json','w').write('['*60000 + ']'*60000)"
expect 2 "/attitude/x/0/0" -- "$glint" validate "$tmp/deep.json"
expect 2 "nesting deeper" -- "$glint" simulate "$tmp/deep.json" --out "$tmp/o1"
expect 2 "nesting deeper" -- "$glint" validate "$tmp/deep_top.json"
# 17. Duplicate keys.
sed 's/"cadence_s": 10/"cadence_s": 10, "cadence_s": 20/' "$minimal" > "$tmp/dup.json"
expect 2 "/time/cadence_s" -- "$glint" validate "$tmp/dup.json"
# 12. Non-regular files.
expect 2 "not a regular file" -- "$glint" validate /dev/zero
variant devzero_table 'd["attitude"] = {"model": "tabulated", "file": "/dev/zero"}'
expect 2 "not a regular file" -- "$glint" validate "$tmp/devzero_table.json"
expect 2 "not a regular file" -- "$glint" geometry --tle-file "$src/assets/tle/goes8_2005-04-20.tle" --site MRO --spk /dev/zero
expect 2 "not a regular file" -- "$glint" analyze /dev/zero
expect 2 "not a regular file" -- "$glint" plot /dev/zero --out "$tmp/p.png"
# 16. Seeds: the full unsigned range, no wrap-around.
expect 2 "--seed" -- "$glint" simulate "$minimal" --seed -1 --out "$tmp/o2"
n=$((n+1))
a=$("$glint" render --scenario "$minimal" --seed 9223372036854775808 2>/dev/null | grep -v '"seed"')
b=$("$glint" render --scenario "$minimal" --seed 9223372036854775809 2>/dev/null | grep -v '"seed"')
[ -n "$a" ] && [ "$a" != "$b" ] || { echo "FAIL seeds 2^63 and 2^63+1 give the same render"; fail=$((fail+1)); }
# 11. --teme: row cap and steps that cannot advance.
expect 2 "more than 1e8 rows" -- "$glint" geometry --teme --tle-file "$src/tests/reference/sgp4/SGP4-VER.TLE" --minutes 0:1e12:1e-6
expect 2 "too small to advance" -- "$glint" geometry --teme --tle-file "$src/tests/reference/sgp4/SGP4-VER.TLE" --minutes 1e12:1e12:1e-6
# 10. Perturbed dense history over its budget: refused before integrating, naming the field.
python3 -c "
import json; d=json.load(open('$here/attitude/envisat_perturbed.json'))
d['attitude']['omega0_radps']=[0,0,100.0]; d['time']={'start_utc': d['time']['start_utc'], 'duration_s': 1e6, 'cadence_s': 1e4}
json.dump(d, open('$tmp/dense.json','w'))"
expect 2 "/attitude" -- "$glint" validate "$tmp/dense.json"
expect 2 "dense-history budget" -- "$glint" simulate "$tmp/dense.json" --out "$tmp/o3"
# 13. Compute budget: printed by validate, refused unless --force.
expect 0 "path samples" -- "$glint" validate "$minimal"
variant huge 'd["render"].update({"resolution": 8192, "spp": 1048576})'
expect 2 "budget_exceeded" -- "$glint" validate --format json "$tmp/huge.json"
expect 0 "ok:" -- "$glint" validate --force "$tmp/huge.json"
expect 2 "--force" -- "$glint" simulate "$tmp/huge.json" --out "$tmp/o4"
# 18. validate runs simulate's pre-epoch checks.
variant y2199 'd["time"]["start_utc"] = "2199-01-01T00:00:00Z"'
expect 2 "/orbit/tle" -- "$glint" validate "$tmp/y2199.json"
variant lon360 'd["observer"]["lon_deg"] = 360'
expect 0 "ok:" -- "$glint" validate "$tmp/lon360.json"
variant lon361 'd["observer"]["lon_deg"] = 361'
expect 2 "/observer/lon_deg" -- "$glint" validate "$tmp/lon361.json"
variant hyper 'd["orbit"] = {"state": {"epoch_utc": "2005-04-20T05:00:00Z", "r_gcrs_m": [7e6, 0, 0], "v_gcrs_mps": [0, 12000, 0]}}'
expect 2 "/orbit/state/v_gcrs_mps" -- "$glint" validate "$tmp/hyper.json"
python3 -c "
import json; d=json.load(open('$src/assets/scenarios/demo.json'))
d['time']={'start_utc':'2005-04-20T05:00:00Z','duration_s':600,'cadence_s':300}
d['render'].update({'resolution': 8, 'spp': 2})
d['object']['articulation']={'theta_sa': {'law': 'table', 't_s': [0, 300], 'angle_deg': [0, 30]}}
json.dump(d, open('$tmp/short_table.json','w'))
d['object']['articulation']={'theta_sa': {'law': 'table', 't_s': [0, 600], 'angle_deg': [0, 30]}}
json.dump(d, open('$tmp/docs_table.json','w'))"
expect 2 "/object/articulation/theta_sa/t_s" -- "$glint" validate "$tmp/short_table.json"
# 9. A decaying orbit: the rows before the decay are kept, the rest flagged `decayed`, the same
# for any thread count. Independent reference: the SGP4 verification output (tcppver.out) has
# 28872 at 50 min from its epoch and SGP4 error 6 at 55 min, so the first decayed epoch lies in
# (50, 55] min after 2005-11-29T00:28:58.94Z.
variant decay 'd["orbit"] = {"tle": ["1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534", "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708"]}; d["time"] = {"start_utc": "2005-11-29T00:30:00Z", "duration_s": 3600, "cadence_s": 60}'
expect 0 "flagged decayed" -- "$glint" validate "$tmp/decay.json"
expect 0 "flagged decayed" -- "$glint" simulate "$tmp/decay.json" --out "$tmp/decay1" --threads 1
expect 0 "" -- "$glint" -q simulate "$tmp/decay.json" --out "$tmp/decay2" --threads 2
n=$((n+1))
if ! cmp -s "$tmp/decay1/lightcurve.csv" "$tmp/decay2/lightcurve.csv"; then echo "FAIL decay: 1 and 2 threads differ"; fail=$((fail+1)); fi
n=$((n+1))
if ! python3 - "$tmp/decay1/lightcurve.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 61, f"{len(rows)} rows, expected 61 (rows are never dropped)"
first = next(i for i, r in enumerate(rows) if "decayed" in r["flags"].split(";"))
t_epoch = 0.02012661 * 86400 - 1800  # the epoch 00:28:58.94 relative to the start 00:30:00, in s
dt_min = (float(rows[first]["t_s"]) - t_epoch) / 60  # + up to one 60-s cadence after the decay
assert 50 < dt_min <= 55 + 1, f"first decayed epoch {dt_min:.2f} min after the element set's epoch"
for r in rows[:first]:
    assert "decayed" not in r["flags"] and r["range_m"] != "", r["epoch_utc"]
for r in rows[first:]:
    assert r["flags"] == "decayed" and r["range_m"] == "" and r["mag_V"] == "", r["epoch_utc"]
PY
then echo "FAIL decay: rows"; fail=$((fail+1)); fi
# 19. The documented articulation table example runs (GEO: the first emission time is before 0).
expect 0 "" -- "$glint" --quiet simulate "$tmp/docs_table.json" --out "$tmp/o5"
n=$((n+1)); [ "$(wc -l < "$tmp/o5/lightcurve.csv")" -eq 4 ] || { echo "FAIL docs table: expected 3 rows"; fail=$((fail+1)); }
# 18 + 20. Attitude tables: missing / not covering the span; relative paths against the scenario's folder.
mkdir -p "$tmp/scen"
printf 'epoch_utc,q_w,q_x,q_y,q_z\n2005-04-20T04:59:00Z,1,0,0,0\n2005-04-20T05:02:00Z,1,0,0,0\n' > "$tmp/scen/att.csv"
printf 'epoch_utc,q_w,q_x,q_y,q_z\n2005-04-20T05:00:10Z,1,0,0,0\n2005-04-20T05:02:00Z,1,0,0,0\n' > "$tmp/scen/late.csv"
variant scen/tab 'd["attitude"] = {"model": "tabulated", "file": "att.csv"}'
variant scen/tab_late 'd["attitude"] = {"model": "tabulated", "file": "late.csv"}'
variant scen/tab_missing 'd["attitude"] = {"model": "tabulated", "file": "nosuch.csv"}'
expect 0 "ok:" -- bash -c "cd / && '$glint' validate '$tmp/scen/tab.json'"
expect 2 "/attitude/file" -- "$glint" validate "$tmp/scen/tab_late.json"
expect 2 "/attitude/file" -- "$glint" validate "$tmp/scen/tab_missing.json"
# 21. User-caused conditions are not internal errors.
variant frames 'd["outputs"] = {"frames_every": 1}'
mkdir -p "$tmp/o6"; : > "$tmp/o6/frames"
expect 2 "frames" -- "$glint" simulate "$tmp/frames.json" --out "$tmp/o6"
# 22. Messages and exit classes.
expect 2 "assets folder" -- "$glint" --assets /nonexistent bands
expect 2 "--lat-deg" -- "$glint" geometry --tle-file "$src/assets/tle/goes8_2005-04-20.tle" --lat-deg nan --lon-deg 0 --alt-m 0
printf '{\n  "a": \xff\xfe\n}\n' > "$tmp/bytes.json"
n=$((n+1))
out=$("$glint" validate "$tmp/bytes.json" 2>&1)
if grep -q $'\xff' <<<"$out"; then echo "FAIL raw bytes echoed"; fail=$((fail+1)); fi
if grep -qF "bytes.json: $tmp/bytes.json" <<<"$out"; then echo "FAIL path repeated: $out"; fail=$((fail+1)); fi
expect 2 "does not exist" -- "$glint" render --model sphere --sun-dir 1,0,0 --obs-dir 0,1,0 --out "$tmp/nosuchdir/x.png"
expect 2 "does not exist" -- "$glint" plot "$tmp/o5/lightcurve.csv" --out "$tmp/nosuchdir/x.png"
sed 's/$/\r/' "$tmp/o5/lightcurve.csv" > "$tmp/crlf.csv"  # CRLF, last column flags
expect 0 "" -- "$glint" plot "$tmp/crlf.csv" --out "$tmp/crlf.png"
# 8. Empty --out.
expect 2 "--out" -- "$glint" simulate "$minimal" --out ""
# 5. Write errors are exit 3, never a silent 0.
expect 3 "io_error" -- "$glint" bands --out /dev/full
expect 3 "io_error" -- bash -c "'$glint' bands > /dev/full"
expect 3 "io_error" -- bash -c "'$glint' validate --format json '$minimal' > /dev/full"
expect 3 "io_error" -- bash -c "'$glint' geometry --tle-file '$src/assets/tle/goes8_2005-04-20.tle' --site MRO --duration-s 60 > /dev/full"
expect 3 "io_error" -- "$glint" attitude "$minimal" --out /dev/full
expect 3 "io_error" -- bash -c "'$glint' render --model sphere --sun-dir 1,0,0 --obs-dir 0,1,0 > /dev/full"
# 6. A failing geometry run leaves an earlier --out file untouched.
echo "earlier results" > "$tmp/geo.csv"
expect 2 "no site named" -- "$glint" geometry --tle-file "$src/assets/tle/goes8_2005-04-20.tle" --site nosuch --out "$tmp/geo.csv"
n=$((n+1)); [ "$(cat "$tmp/geo.csv")" = "earlier results" ] || { echo "FAIL geometry truncated --out"; fail=$((fail+1)); }
n=$((n+1)); ls -A "$tmp" | grep -q '\.tmp-' && { echo "FAIL temporary files left: $(ls -A "$tmp")"; fail=$((fail+1)); }

# 4. One run per output folder: a second run fails clearly while the folder is locked.
mkdir -p "$tmp/o7"
flock "$tmp/o7/.glint.lock" sleep 20 & holder=$!
sleep 0.5
expect 2 "another glint run" -- "$glint" simulate "$minimal" --out "$tmp/o7"
kill $holder 2>/dev/null; wait $holder 2>/dev/null
# 7. A manifest names this run's files; a rerun without the plot removes the stale PNG.
n=$((n+1)); grep -q '"lightcurve.png"' "$tmp/o5/manifest.json" || { echo "FAIL manifest lacks the plot"; fail=$((fail+1)); }
python3 -c "
import json; d=json.load(open('$tmp/docs_table.json')); d['outputs']={'plot': False}; json.dump(d, open('$tmp/docs_noplot.json','w'))"
expect 0 "" -- "$glint" --quiet simulate "$tmp/docs_noplot.json" --out "$tmp/o5"
n=$((n+1)); [ ! -e "$tmp/o5/lightcurve.png" ] && ! grep -q png "$tmp/o5/manifest.json" || { echo "FAIL stale lightcurve.png kept"; fail=$((fail+1)); }
# 7. SIGTERM / SIGINT: temporary files removed, exit 143 / 130.
python3 -c "
import json; d=json.load(open('$tmp/docs_table.json')); d['object'].pop('articulation')
d['time']={'start_utc':'2005-04-20T05:00:00Z','duration_s':3600,'cadence_s':1}; d['render'].update({'resolution': 32, 'spp': 16})
json.dump(d, open('$tmp/long.json','w'))"
for sig in TERM INT; do
  n=$((n+1))
  rm -rf "$tmp/o8"
  "$glint" --quiet simulate "$tmp/long.json" --out "$tmp/o8" --force 2>/dev/null & pid=$!
  for _ in $(seq 1 200); do compgen -G "$tmp/o8/*.part" >/dev/null && break; sleep 0.1; done
  kill -$sig $pid; wait $pid; rc=$?
  want=$([ $sig = TERM ] && echo 143 || echo 130)
  if [ $rc -ne $want ]; then echo "FAIL SIG$sig: exit $rc, expected $want"; fail=$((fail+1));
  elif compgen -G "$tmp/o8/*.part" >/dev/null; then echo "FAIL SIG$sig left $(ls "$tmp/o8")"; fail=$((fail+1)); fi
done

echo "hardening: $((n-fail)) passed, $fail failed"
[ $fail -eq 0 ]
