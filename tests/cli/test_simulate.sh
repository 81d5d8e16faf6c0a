#!/usr/bin/env bash
# End-to-end: `glint simulate` writes the light-curve files with the contract columns, frames on
# request, and fails with exit 2 (nothing written) on a bad scenario; `glint render --scenario`
# prints the render contract for a scenario's epoch.
set -u
glint=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n+1)); if ! eval "$1"; then echo "FAIL: $2"; fail=$((fail+1)); fi; }

scenario() {  # scenario CADENCE_S EXTRA_TOP_LEVEL_JSON
  cat <<JSON
{"schema": "glint.scenario/1", "object": {"model": "sphere"},
 "orbit": {"tle": ["1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468",
                   "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696"]},
 "observer": {"site": "MRO"},
 "time": {"start_utc": "2005-04-20T05:00:00Z", "duration_s": 40, "cadence_s": $1},
 "attitude": {"model": "torque_free", "q0": [1, 0, 0, 0], "omega0_radps": [0, 0, 0.01]},
 "render": {"bands": ["V"], "spp": 4, "resolution": 16}$2}
JSON
}
scenario 10 "" > "$tmp/s.json"
scenario 10 ', "outputs": {"frames_every": 2, "frame_format": "png"}' > "$tmp/frames.json"
"$glint" -q simulate "$tmp/frames.json" --out "$tmp/out" > "$tmp/log" 2>&1
ok '[ $? -eq 0 ]' "simulate exit code ($(cat "$tmp/log"))"
contract='epoch_utc,t_s,mag_V,mag_V_sigma,intensity_V_m2,phase_angle_deg,range_m,az_deg,el_deg,airmass,sunlit_fraction,sun_dir_body_x,sun_dir_body_y,sun_dir_body_z,obs_dir_body_x,obs_dir_body_y,obs_dir_body_z,q_w,q_x,q_y,q_z,flags'
ok 'head -1 "$tmp/out/lightcurve.csv" | grep -q "^$contract"' "CSV header follows the contract"
ok '[ "$(($(wc -l < "$tmp/out/lightcurve.csv") - 1))" -eq 5 ]' "5 rows for 40 s at 10 s"
ok 'grep -q "\"metadata\"" "$tmp/out/lightcurve.json" && grep -q "\"glint_version\"" "$tmp/out/lightcurve.json"' "JSON has metadata"
ok '[ -s "$tmp/out/lightcurve.png" ]' "plot written"
ok '[ "$(ls "$tmp/out/frames" | wc -l)" -eq 3 ]' "frames of epochs 0, 2, 4"
# Every row observable at 05:00 UTC from MRO (night, 50 deg up): magnitudes present.
ok '[ -z "$(awk -F, "NR>1 && \$3==\"\"" "$tmp/out/lightcurve.csv")" ]' "magnitudes present"

# --seed derives a variant: the echoed scenario says the seed that ran, and the seed changes the noise.
"$glint" -q simulate "$tmp/s.json" --out "$tmp/seed9" --seed 9 > /dev/null 2>&1
"$glint" -q simulate "$tmp/s.json" --out "$tmp/seed0" > /dev/null 2>&1
ok 'python3 -c "import json,sys; m=json.load(open(sys.argv[1]))[\"metadata\"]; sys.exit(not (m[\"scenario\"][\"render\"][\"seed\"] == 9 and m[\"seed\"] == 9 and m[\"scenario\"][\"render\"][\"spp\"] == 4))" "$tmp/seed9/lightcurve.json"' "--seed 9 echoed in the scenario"
ok '! cmp -s "$tmp/seed9/lightcurve.csv" "$tmp/seed0/lightcurve.csv"' "--seed changes the noise"
# Seeds take the full unsigned 64-bit range exactly (docs/limits.md); beyond it is an input error.
"$glint" -q simulate "$tmp/s.json" --out "$tmp/seedmax" --seed 18446744073709551615 > /dev/null 2>&1; rc=$?
ok '[ $rc -eq 0 ] && python3 -c "import json,sys; sys.exit(json.load(open(sys.argv[1]))[\"metadata\"][\"seed\"] != 18446744073709551615)" "$tmp/seedmax/lightcurve.json"' "seed 2^64 - 1 runs and is echoed exactly (got $rc)"
"$glint" -q simulate "$tmp/s.json" --out "$tmp/seedbig" --seed 18446744073709551616 > "$tmp/err" 2>&1; rc=$?
ok '[ $rc -eq 2 ] && grep -q -- "--seed" "$tmp/err"' "a seed beyond 2^64 - 1 is an input error on --seed (got $rc)"

scenario -10 "" > "$tmp/bad.json"
"$glint" -q simulate "$tmp/bad.json" --out "$tmp/bad" > "$tmp/err" 2>&1; rc=$?
ok '[ $rc -eq 2 ]' "bad scenario exits 2 (got $rc)"
ok 'grep -q "/time/cadence_s" "$tmp/err"' "error names /time/cadence_s"
ok '[ ! -e "$tmp/bad/lightcurve.csv" ]' "nothing written for a bad scenario"

"$glint" -q render --scenario "$tmp/s.json" --epoch 2005-04-20T05:00:20Z > "$tmp/r.json" 2>&1
ok 'grep -q "\"intensity_m2\"" "$tmp/r.json" && grep -q "\"intensity_sigma_m2\"" "$tmp/r.json" && grep -q "\"render_s\"" "$tmp/r.json"' "render --scenario contract"
ok 'grep -q "2005-04-20T05:00:20.000Z" "$tmp/r.json"' "render --scenario epoch"
"$glint" -q render --epoch 2005-04-20T05:00:20Z --model sphere --sun-dir 1,0,0 --obs-dir 0,1,0 > /dev/null 2>&1; rc=$?
ok '[ $rc -eq 2 ]' "--epoch without --scenario exits 2"
echo "simulate: $((n-fail)) passed, $fail failed"
[ $fail -eq 0 ]
