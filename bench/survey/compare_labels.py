#!/usr/bin/env python3
"""Does a survey's frequency analysis see its render budget? Compares two runs of the same
curves (two `glint survey` folders, finished or not, e.g. the committed 4-spp budget and a
1%-adaptive run of a shard of it) curve by curve from curves/*.json: the labels of the three
most significant peaks, whether the dominant frequencies agree to 0.01 f_phi, and the
histograms of the dominant and second labels over the common curves. For each curve whose
dominant label differs it prints both runs' first two peaks (label, f / f_phi, amplitude), so a
swap of two near-equal peaks can be told from a real change.
Usage: python3 bench/survey/compare_labels.py RUN_A RUN_B"""
import collections, sys

from survey_records import load_records, peak_label, ranked_labels, significant

if len(sys.argv) != 3:
    sys.exit(__doc__)

a, b = load_records(sys.argv[1]), load_records(sys.argv[2])
common = sorted(set(a) & set(b))
if not common:
    sys.exit("no curve is in both runs")
same_rank = [0, 0, 0]
same_set = same_f1 = 0
changed = []
for c in common:
    la, lb = ranked_labels(a[c], 3), ranked_labels(b[c], 3)
    for k in range(3):
        same_rank[k] += la[k] == lb[k]
    same_set += sorted(la) == sorted(lb)
    sa, sb = significant(a[c]), significant(b[c])
    if sa and sb and abs(sa[0]["frequency_hz"] - sb[0]["frequency_hz"]) * a[c]["p_phi_s"] <= 0.01:
        same_f1 += 1
    if la[0] != lb[0]:
        changed.append(c)
n = len(common)
print(f"{n} common curves")
for k, name in enumerate(("dominant", "second", "third")):
    print(f"{name} label equal: {same_rank[k]} ({same_rank[k] / n:.0%})")
print(f"same three labels in any order: {same_set} ({same_set / n:.0%})")
print(f"dominant frequency equal to 0.01 f_phi: {same_f1} ({same_f1 / n:.0%})")


def peaks(r):
    return ", ".join(f"{peak_label(p)} {p['frequency_hz'] * r['p_phi_s']:.2f} amp {p['amplitude']:.3f}"
                     for p in significant(r)[:2])


for c in changed:
    print(f"curve {c}: A {peaks(a[c])} | B {peaks(b[c])}")
for rank, name in ((0, "dominant"), (1, "second")):
    for tag, run in (("A", a), ("B", b)):
        h = collections.Counter(ranked_labels(run[c], 3)[rank] for c in common)
        print(f"{name} {tag}: " + ", ".join(f"{k} {v}" for k, v in h.most_common()))
