#!/usr/bin/env python3
"""Histograms of the finished curves of a survey folder that is not complete (an interrupted
or still running `glint survey`): the same labels as survey.csv / histogram_*.csv — rank r is
the r-th *significant* peak by amplitude, "none" if there is none — from curves/*.json.
Usage: python3 bench/survey/partial_summary.py OUT_DIR"""
import collections, sys

from survey_records import load_records, peak_label, ranked_labels

recs = [r for _, r in sorted(load_records(sys.argv[1]).items())]
print(f"{len(recs)} finished curves")
for rank, name in ((0, "dominant"), (1, "second")):
    c = collections.Counter(ranked_labels(r, rank + 1)[rank] for r in recs)
    print(f"{name}: " + ", ".join(f"{k} {v}" for k, v in c.most_common()))
top = collections.Counter()
for r in recs:
    for p in r["peaks"][:5]:
        if p["significant"]:
            top[peak_label(p)] += 1
print("all significant peaks (top 5 per curve): " + ", ".join(f"{k} {v}" for k, v in top.most_common(12)))
amax = [max((p["frequency_hz"] for p in r["peaks"][:1]), default=0) * r["p_phi_s"] for r in recs if r["peaks"]]
print("dominant frequency / f_phi: " + " ".join(f"{a:.2f}" for a in amax))
