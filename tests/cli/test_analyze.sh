#!/usr/bin/env bash
# glint analyze: peaks of a synthetic curve (known frequency), JSON output, plots; bad input
# exits 2 naming the problem; a constant curve reports "no significant peak".
set -euo pipefail
glint="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# 2 f_phi = 2/422.4 Hz sinusoid plus a weaker f_phi + f_psi term, 10 s cadence, 1 h, with a gap.
python3 - "$tmp/curve.csv" <<'PY'
import math, sys, random
random.seed(1)
fphi, fpsi = 1/422.4, 1/1549.8
with open(sys.argv[1], "w") as f:
    f.write("epoch_utc,t_s,mag_V,mag_V_sigma,p_phi_s,p_psi_s,flags\n")
    for i in range(361):
        t = 10.0 * i
        if 1500 <= t < 1800:
            f.write(f"2005-04-20T05:{i//6:02d}:{(i%6)*10:02d}Z,{t},,,422.4,1549.8,umbra\n"); continue
        m = 12 + 0.4*math.sin(2*math.pi*2*fphi*t) + 0.15*math.sin(2*math.pi*(fphi+fpsi)*t+1) + random.gauss(0, 0.02)
        f.write(f"2005-04-20T05:{i//6:02d}:{(i%6)*10:02d}Z,{t},{m},0.02,422.4,1549.8,\n")
PY
"$glint" analyze "$tmp/curve.csv" --plots "$tmp/plots" > "$tmp/table"
grep -q "2f_phi" "$tmp/table" || { echo "dominant peak not labelled 2f_phi"; cat "$tmp/table"; exit 1; }
for p in curve_periodogram.png curve_folded.png; do
  head -c 8 "$tmp/plots/$p" | od -An -tx1 | grep -q "89 50 4e 47" || { echo "$p is not a PNG"; exit 1; }
done
"$glint" analyze "$tmp/curve.csv" --format json --no-plots > "$tmp/out.json"
python3 - "$tmp/out.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
p = j["peaks"][0]
assert j["rows_skipped"] == 30, j["rows_skipped"]
assert j["weighted"] is True and "unweighted_because" not in j, j  # every row with a value has a sigma
assert abs(p["frequency_hz"] - 2/422.4) < 0.5/3600, p
assert p["label"]["text"] == "2f_phi" and p["fap"] < 1e-6, p
PY

expect_rc2() {  # $1 file, $2 text in the error
  set +e; "$glint" analyze "$1" --no-plots > /dev/null 2> "$tmp/err"; rc=$?; set -e
  [ "$rc" -eq 2 ] || { echo "expected exit 2 for $1, got $rc"; cat "$tmp/err"; exit 1; }
  grep -qF -- "$2" "$tmp/err" || { echo "error should mention '$2':"; cat "$tmp/err"; exit 1; }
}
expect_rc2 "$tmp/missing.csv" "cannot open"
printf 'a,b\n1,2\n' > "$tmp/nocols.csv";              expect_rc2 "$tmp/nocols.csv" "t_s or epoch_utc"
printf 't_s,flux\n0,1\n' > "$tmp/nomag.csv";           expect_rc2 "$tmp/nomag.csv" "mag_<band>"
printf 't_s,mag_V\n0,12\n10,12.5\n' > "$tmp/two.csv";   expect_rc2 "$tmp/two.csv" "at least 8"
printf 't_s,mag_V\n0,12\n10,x\n' > "$tmp/cell.csv";     expect_rc2 "$tmp/cell.csv" "line 3, mag_V"
printf 't_s,mag_V\n0,12\n0,12\n' > "$tmp/dup.csv";      expect_rc2 "$tmp/dup.csv" "increase strictly"
: > "$tmp/empty.csv";                                   expect_rc2 "$tmp/empty.csv" "empty file"
# Errors: a negative or infinite sigma is bad input; a zero or missing one makes the fit
# unweighted, and the output says which row did it.
sig_curve() {  # $1 file, $2 sigma of the second row
  { echo "t_s,mag_V,mag_V_sigma"; for i in $(seq 0 19); do s=0.02; [ "$i" -eq 1 ] && s="$2"; echo "$((i*10)),$((12 + i % 3)),$s"; done; } > "$1"
}
sig_curve "$tmp/negsig.csv" -0.1; expect_rc2 "$tmp/negsig.csv" "line 3, mag_V_sigma: expected a finite 1-sigma error >= 0"
sig_curve "$tmp/infsig.csv" inf;  expect_rc2 "$tmp/infsig.csv" "line 3, mag_V_sigma"
sig_curve "$tmp/zerosig.csv" 0
"$glint" analyze "$tmp/zerosig.csv" --no-plots > "$tmp/table"
grep -q "weights none (.*line 3 has mag_V_sigma 0)" "$tmp/table" || { echo "zero sigma not reported"; cat "$tmp/table"; exit 1; }
sig_curve "$tmp/nosig.csv" ""
"$glint" analyze "$tmp/nosig.csv" --no-plots --format json | grep -q '"unweighted_because": ".*line 3 has no mag_V_sigma"' \
  || { echo "missing sigma not reported"; exit 1; }
"$glint" analyze "$tmp/curve.csv" --no-plots --weights none | grep -q "weights none (--weights none)" \
  || { echo "--weights none not reported"; exit 1; }
{ echo "t_s,mag_V"; for i in $(seq 0 99); do echo "$((i*10)),12.25"; done; } > "$tmp/const.csv"
"$glint" analyze "$tmp/const.csv" > "$tmp/table"
grep -q "no significant peak" "$tmp/table" || { echo "constant curve"; cat "$tmp/table"; exit 1; }
"$glint" analyze "$tmp/const.csv" --format json | grep -q '"note": "no significant peak"'
echo "test_analyze: ok"
