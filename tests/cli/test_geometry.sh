#!/usr/bin/env bash
# End-to-end tests of `glint geometry`: usage: bash test_geometry.sh <glint-binary> <source-dir>
#  1. --teme on the SGP4 verification set reproduces tcppver.out (1e-6 km, 1e-9 km/s) and
#     reports the reference error codes in order (1 1 6 6 4 3 6)
#  2. CSV and JSON tables for GOES 8 and Envisat from named sites: the contract columns,
#     row count, and physical checks (GEO radius, range = c·τ, ν and elevation ranges)
#  3. bad input exits 2 with a message naming the field
set -u
GLINT="$1"
SRC="$2"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail=0
pass=0
check() {  # check <name> <command...>
  local name="$1"; shift
  if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name"; fail=$((fail + 1)); fi
}

# ---- 1. raw SGP4 verification
"$GLINT" --quiet geometry --teme --tle-file "$SRC/tests/reference/sgp4/SGP4-VER.TLE" > "$TMP/teme.out"
verify_teme() {
  awk -v out="$TMP/teme.out" '
    FNR == 1 { file++ }
    file == 1 { if ($2 == "xx") { b++; r = 0; next } r++; for (k = 1; k <= 7; k++) ref[b, r, k] = $k; next }
    file == 2 {
      if ($2 == "xx") { b2++; r2 = 0; next }
      if ($2 == "error") { codes = codes $3 " "; next }
      r2++
      if (!((b2, r2, 1) in ref)) { print "no reference row for block " b2 " row " r2; bad++; next }
      if ($1 - ref[b2, r2, 1] > 1e-9 || ref[b2, r2, 1] - $1 > 1e-9) { print "time mismatch " $1; bad++ }
      for (k = 2; k <= 4; k++) { d = $k - ref[b2, r2, k]; if (d < 0) d = -d; if (d > 1e-6) { print "r mismatch " $0; bad++ } }
      for (k = 5; k <= 7; k++) { d = $k - ref[b2, r2, k]; if (d < 0) d = -d; if (d > 1e-9) { print "v mismatch " $0; bad++ } }
      n++
    }
    END {
      if (codes != "1 1 6 6 4 3 6 ") { print "error codes: " codes; bad++ }
      if (n < 660) { print "only " n " states compared"; bad++ }
      exit bad > 0
    }' "$SRC/tests/reference/sgp4/tcppver.out" "$TMP/teme.out"
}
check "teme verification set" verify_teme
# --minutes override and 'a' mode run
"$GLINT" --quiet geometry --teme --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --minutes 0:1440:720 > "$TMP/goes_teme.out"
check "teme --minutes rows" test "$(grep -c '^ ' "$TMP/goes_teme.out")" -eq 3

bad_input() {  # bad_input <expected text> <args...>
  local want="$1"; shift
  "$GLINT" --quiet geometry "$@" > /dev/null 2> "$TMP/err"
  local rc=$?
  [ $rc -eq 2 ] && grep -q -- "$want" "$TMP/err" || { echo "rc=$rc: $(cat "$TMP/err")"; return 1; }
}

# ---- 2. geometry tables
"$GLINT" --quiet geometry --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site "USNO Flagstaff" \
  --start 2005-04-20T04:00:00Z --duration-s 3600 --cadence-s 60 > "$TMP/goes.csv"
header=$(head -1 "$TMP/goes.csv")
for col in epoch_utc t_s r_sat_gcrs_x_m r_sat_gcrs_y_m r_sat_gcrs_z_m v_sat_gcrs_x_mps v_sat_gcrs_y_mps v_sat_gcrs_z_mps \
  r_sun_gcrs_x_m r_sun_gcrs_y_m r_sun_gcrs_z_m r_obs_gcrs_x_m r_obs_gcrs_y_m r_obs_gcrs_z_m az_deg el_deg range_m airmass \
  phase_angle_deg sunlit_fraction sun_el_deg light_time_s; do
  check "column $col" grep -q "\(^\|,\)$col\(,\|$\)" <<< "$header"
done
check "GOES rows" test "$(($(wc -l < "$TMP/goes.csv") - 1))" -eq 61
physical() {  # GEO radius within 42164 ± 400 km, range = c·τ, 0 ≤ ν ≤ 1, |el| ≤ 90
  awk -F, -v geo="$1" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { r = sqrt($c["r_sat_gcrs_x_m"]^2 + $c["r_sat_gcrs_y_m"]^2 + $c["r_sat_gcrs_z_m"]^2)
      if (geo && (r < 41764e3 || r > 42564e3)) { print "GEO radius " r; bad++ }
      if (!geo && (r < 7000e3 || r > 7300e3)) { print "LEO radius " r; bad++ }
      d = $c["range_m"] - 299792458 * $c["light_time_s"]; if (d < 0) d = -d; if (d > 1e-3) { print "range vs tau " d; bad++ }
      if ($c["sunlit_fraction"] < 0 || $c["sunlit_fraction"] > 1) { print "nu " $c["sunlit_fraction"]; bad++ }
      if ($c["el_deg"] < -90 || $c["el_deg"] > 90) { print "el " $c["el_deg"]; bad++ }
      n++ }
    END { exit (bad > 0 || n == 0) }' "$2"
}
check "GOES physical" physical 1 "$TMP/goes.csv"
"$GLINT" --quiet geometry --tle-file "$SRC/assets/tle/envisat_2013-05-07.tle" --site Zimmerwald --duration-s 6000 --cadence-s 10 > "$TMP/envisat.csv"
check "Envisat rows" test "$(($(wc -l < "$TMP/envisat.csv") - 1))" -eq 601
check "Envisat physical" physical 0 "$TMP/envisat.csv"
# an orbit of 100 min passes through the Earth's shadow: both ν = 0 and ν = 1 occur
check "Envisat eclipse" bash -c "cut -d, -f20 '$TMP/envisat.csv' | grep -q '^0$' && cut -d, -f20 '$TMP/envisat.csv' | grep -q '^1$'"
check "no value is an empty cell" bash -c "! grep -qi 'nan\|inf' '$TMP/envisat.csv' && cut -d, -f18 '$TMP/envisat.csv' | grep -q '^$'"
"$GLINT" --quiet geometry --tle "1 27386U 02009A   13127.45641789  .00000089  00000-0  44087-4 0  3555" \
  "2 27386  98.4303 196.5510 0001204  87.6383 272.4946 14.37606880585289" --lat-deg 46.8772 --lon-deg 7.4652 --alt-m 951 \
  --duration-s 6000 --cadence-s 10 --format json > "$TMP/envisat.json"
check "JSON shape" bash -c "head -2 '$TMP/envisat.json' | grep -q '^{\"format\":\"glint-geometry/1\",\$' && head -2 '$TMP/envisat.json' | grep -q '^\"columns\":\[\"epoch_utc\"' && test \$(grep -c '^{\"epoch_utc\":' '$TMP/envisat.json') -eq 601 && grep -q '^\"metadata\":' '$TMP/envisat.json'"
# explicit coordinates equal to the named site give the same numbers
# JSON rows are objects keyed by column: drop the keys, null is the empty CSV cell, same number text.
check "explicit = named site" bash -c "diff <(cut -d, -f1-22 '$TMP/envisat.csv' | tail -n +2) <(sed -n 's/^{\(.*\)},\?$/\1/p' '$TMP/envisat.json' | sed 's/\"[a-z_0-9]*\"://g' | tr -d '\"' | sed 's/null//g' | cut -d, -f1-22) > /dev/null"

# UT1 − UTC from --eop turns the site about the pole: 0.5 s ≈ 7.29e-5·0.5 rad → r·cos(lat)·ω·0.5 ≈ 153 m at MRO
printf '# mjd ut1-utc\n53479 0.5\n53481 0.5\n' > "$TMP/eop.txt"
"$GLINT" --quiet geometry --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO > "$TMP/a.csv"
"$GLINT" --quiet geometry --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO --eop "$TMP/eop.txt" > "$TMP/b.csv"
eop_shift() {
  paste -d, <(tail -1 "$TMP/a.csv" | cut -d, -f12-14) <(tail -1 "$TMP/b.csv" | cut -d, -f12-14) |
    awk -F, '{ d = sqrt(($1-$4)^2 + ($2-$5)^2 + ($3-$6)^2); e0 = 6372.8e3 * cos(33.9849 * 3.14159265 / 180) * 7.2921e-5 * 0.5
               if (d < e0 - 2 || d > e0 + 2) { print "shift " d " expected " e0; exit 1 } }'
}
check "EOP shifts the site by omega*dUT1" eop_shift
check "EOP outside the table" bad_input "outside the EOP table" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO --eop "$TMP/eop.txt" --start 2005-05-01T00:00:00Z

# ---- 3. bad input
check "bad checksum" bad_input "column 69" --tle "1 27386U 02009A   13127.45641789  .00000089  00000-0  44087-4 0  3554" \
  "2 27386  98.4303 196.5510 0001204  87.6383 272.4946 14.37606880585289" --site MRO
check "unknown site" bad_input "known sites" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site Nowhere
check "bad date" bad_input "--start" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO --start 2005-02-30T00:00:00Z
check "latitude range" bad_input "latitude" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --lat-deg 95 --lon-deg 0 --alt-m 0
check "missing site" bad_input "observer is required" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle"
check "cadence" bad_input "cadence" --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO --cadence-s 0

# ---- 4. a scenario file gives the same rows as the equivalent flags
scenario_rows() {
  "$GLINT" --quiet geometry --scenario "$SRC/assets/scenarios/demo.json" > "$TMP/scen.csv" &&
  "$GLINT" --quiet geometry --tle-file "$SRC/assets/tle/goes8_2005-04-20.tle" --site MRO --start 2005-04-20T05:00:00Z \
    --duration-s 3600 --cadence-s 5 > "$TMP/flags.csv" &&
  [ "$(wc -l < "$TMP/scen.csv")" -eq 722 ] && cmp -s "$TMP/scen.csv" "$TMP/flags.csv"
}
check "scenario file = flags" scenario_rows
check "scenario excludes flags" bad_input "excludes" --scenario "$SRC/assets/scenarios/demo.json" --site MRO

echo "geometry CLI: $pass passed, $fail failed"
[ $fail -eq 0 ]
