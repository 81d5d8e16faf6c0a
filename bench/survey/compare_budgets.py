#!/usr/bin/env python3
"""True error of one survey run's curves against another run of the same curves at a larger
budget (both `--keep curves`, different seeds): per epoch the relative V-intensity difference
d = I_test / I_ref - 1; since the reference is unbiased and independent, E[d^2] = err^2 + sigma_ref^2,
so the test budget's true rms error is sqrt(mean(d^2) - mean(sigma_ref^2)) (docs/surveys.md).
Also prints the quantiles of |d| (they include the reference's own noise, which bounds them on
the dark epochs), the calibration of the reported sigmas (z = d / sqrt(sigma_ref^2 + sigma_test^2)),
and, since that calibration holds, the quantiles of each run's reported sigma: a view of the
test budget that the reference's noise does not blur.
Usage: bench/survey/compare_budgets.py REF_DIR TEST_DIR"""
import csv, glob, math, os, sys

ref, test = sys.argv[1], sys.argv[2]
rows = []  # (d, sigma_ref, sigma_test), relative
for f in sorted(glob.glob(os.path.join(ref, "curves", "curve_*.csv"))):
    g = os.path.join(test, "curves", os.path.basename(f))
    if not os.path.exists(g):
        continue
    by_t = {r["t_s"]: r for r in csv.DictReader(open(f))}
    for r in csv.DictReader(open(g)):
        a = by_t.get(r["t_s"])
        if not a or not r["mag_V"] or not a["mag_V"]:
            continue
        d = 10 ** (-0.4 * (float(r["mag_V"]) - float(a["mag_V"]))) - 1
        k = math.log(10) / 2.5  # sigma_I / I = k sigma_mag
        rows.append((d, k * float(a["mag_V_sigma"]), k * float(r["mag_V_sigma"])))
if not rows:
    sys.exit("no common curves with magnitudes")
n = len(rows)
ms = sum(d * d - sr * sr for d, sr, _ in rows) / n
q = sorted(abs(d) for d, _, _ in rows)
z = [d / math.hypot(sr, st) for d, sr, st in rows if math.hypot(sr, st) > 0]
print(f"{n} epochs in {n // 553 if n % 553 == 0 else '?'} curves")
print(f"true rms relative error of {test}: {100 * math.sqrt(max(ms, 0)):.2f}% "
      f"(reference rms sigma {100 * math.sqrt(sum(sr * sr for _, sr, _ in rows) / n):.2f}%)")
print(f"|d| median {100 * q[n // 2]:.2f}%, 75% {100 * q[3 * n // 4]:.2f}%, 90% {100 * q[9 * n // 10]:.2f}%, "
      f"99% {100 * q[99 * n // 100]:.1f}%; epochs with |d| <= 1%: {sum(x <= 0.01 for x in q) / n:.0%}")
print(f"z = d / sqrt(sigma_ref^2 + sigma_test^2): rms {math.sqrt(sum(x * x for x in z) / len(z)):.2f}, "
      f"|z| > 3: {sum(abs(x) > 3 for x in z) / len(z):.1%} (Gaussian: 0.3%)")
for name, col in (("test", 2), ("reference", 1)):
    s = sorted(r[col] for r in rows)
    print(f"reported sigma of the {name}: median {100 * s[n // 2]:.2f}%, 75% {100 * s[3 * n // 4]:.2f}%, "
          f"90% {100 * s[9 * n // 10]:.2f}%, 99% {100 * s[99 * n // 100]:.1f}%; "
          f"epochs with sigma <= 1%: {sum(x <= 0.01 for x in s) / n:.1%}")
