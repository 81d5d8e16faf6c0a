#!/usr/bin/env python3
"""Re-analyses the kept curves of a survey (`glint survey --keep curves`) with other analysis
settings and prints the dominant and second-dominant harmonic-label histograms, so the
choices of the analysis (magnitude vs flux, 1/sigma^2 weights, detrending) can be compared on
the same rendered curves (docs/surveys.md, "Beside the thesis").
Usage: bench/survey/reanalyze.py GLINT SURVEY_OUT_DIR [glint analyze options...]
e.g.   bench/survey/reanalyze.py build/bin/glint out --quantity flux --weights none
"""
import collections, glob, json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

glint, out, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
if "--weights" not in extra:  # as the survey analyses: unweighted (run_survey.cpp says why)
    extra += ["--weights", "none"]
curves = sorted(glob.glob(os.path.join(out, "curves", "curve_*.csv")))
if not curves:
    sys.exit(f"no curves in {out}/curves (run the survey with --keep curves)")


def labels(csv_path):
    meta = json.load(open(csv_path[:-4] + ".json"))
    cmd = [glint, "-q", "analyze", csv_path, "--no-plots", "--format", "json",
           "--p-phi", repr(meta["p_phi_s"]), "--p-psi", repr(meta["p_psi_s"])] + extra
    a = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    sig = sorted((p for p in a["peaks"] if p["significant"]), key=lambda p: p["rank"])
    name = lambda p: p["label"]["text"] if p["label"] and p["label"]["matched"] else "unmatched"
    f_phi = 1.0 / meta["p_phi_s"]
    return ([name(p) for p in sig[:2]] + ["none", "none"])[:2], [p["frequency_hz"] / f_phi for p in sig[:1]]


with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
    results = list(pool.map(labels, curves))
n = len(results)
print(f"{n} curves, glint analyze {' '.join(extra) or '(defaults)'}")
for rank, title in ((0, "dominant"), (1, "second")):
    c = collections.Counter(r[0][rank] for r in results)
    print(f"  {title}: " + ", ".join(f"{k} {v / n:.0%}" for k, v in c.most_common(8)))
ratios = [r[1][0] for r in results if r[1]]
if ratios:
    print(f"  dominant above 4.5 f_phi: {sum(x > 4.5 for x in ratios) / n:.0%}; "
          f"2 or 4 f_phi (label): {sum(r[0][0] in ('2f_phi', '4f_phi') for r in results) / n:.0%}")
