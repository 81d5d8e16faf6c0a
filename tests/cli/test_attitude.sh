#!/usr/bin/env bash
# End-to-end test of `glint attitude`: output contract columns, row count, elements of the
# scenario's tumbling state, JSON output, and exit code 2 with the JSON pointer on bad input.
set -euo pipefail
glint="$1"; src="$2"
dir="$src/tests/cli/attitude"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT

"$glint" -q attitude "$dir/goes8_torque_free.json" --out "$tmp/a.csv"
head -1 "$tmp/a.csv" | grep -q '^epoch_utc,t_s,q_w,q_x,q_y,q_z,omega_body_x_rad_s,omega_body_y_rad_s,omega_body_z_rad_s,h_gcrs_x_kgm2ps,h_gcrs_y_kgm2ps,h_gcrs_z_kgm2ps,kinetic_energy_j,id_kgm2,omega_e_radps,alpha_deg,beta_deg,mode,p_phi_s,p_psi_s' \
  || { echo "header does not follow the output contract"; exit 1; }
rows=$(($(wc -l < "$tmp/a.csv") - 1))
[ "$rows" -eq 61 ] || { echo "expected 61 rows (3600 s at 60 s), got $rows"; exit 1; }
# First row: the elements the scenario asked for (I_d 3520, P_phi 422.4 s, alpha 202, beta 77, SAM+).
awk -F, 'NR==2 { if ($14 < 3519.999 || $14 > 3520.001 || $19 < 422.39 || $19 > 422.41 || $16 < 201.999 || $16 > 202.001 ||
                   $17 < 76.999 || $17 > 77.001 || $18 != "SAM+") { print "first row elements wrong: " $0; exit 1 } }' "$tmp/a.csv"

"$glint" -q attitude "$dir/goes8_torque_free.json" --format json > "$tmp/a.json"
head -1 "$tmp/a.json" | grep -q '^{"format":"glint-attitude/1",$' && grep -q '^{"epoch_utc":' "$tmp/a.json" && grep -q '"p_psi_s":' "$tmp/a.json" &&
  grep -q '^"metadata":' "$tmp/a.json" || { echo "json output malformed"; exit 1; }

sed 's/"phi0_deg": 0,/"phi0_deg": 0, "bogus": 1,/' "$dir/goes8_torque_free.json" > "$tmp/bad.json"
set +e
"$glint" -q attitude "$tmp/bad.json" > /dev/null 2> "$tmp/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad input must exit 2, got $rc"; exit 1; }
grep -q '/attitude/elements/bogus' "$tmp/err.txt" || { echo "error must name /attitude/elements/bogus"; cat "$tmp/err.txt"; exit 1; }
# Perturbed (GG d/o 12 + eddy current): 600 s at 30 s cadence; |H| changes by less than 1e-3.
"$glint" -q attitude "$dir/envisat_perturbed.json" --out "$tmp/p.csv"
rows=$(($(wc -l < "$tmp/p.csv") - 1))
[ "$rows" -eq 21 ] || { echo "perturbed: expected 21 rows, got $rows"; exit 1; }
awk -F, 'NR==2 { h0 = sqrt($10*$10 + $11*$11 + $12*$12) } NR>2 { h = sqrt($10*$10 + $11*$11 + $12*$12);
          if (h / h0 > 1.001 || h / h0 < 0.999) { print "perturbed |H| jumped: " $0; exit 1 } }' "$tmp/p.csv"
echo "test_attitude: 1 passed, 0 failed"
