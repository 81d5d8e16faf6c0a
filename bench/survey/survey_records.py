"""The per-curve records of a `glint survey` folder (curves/curve_*.json, finished curves only)
and the histograms' labelling rule, shared by the scripts here: rank r is the r-th *significant*
peak by amplitude, "none" if there is none, "unmatched" if no harmonic matched it."""
import glob, json, os, sys


def load_records(folder):
    """{curve index: record} of the folder's finished curves."""
    out = {}
    for path in glob.glob(os.path.join(folder, "curves", "curve_*.json")):
        try:
            with open(path) as f:
                r = json.load(f)
            out[r["curve"]] = r
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"{path}: not a survey curve record ({e!r})")
    return out


def significant(r):
    return [p for p in r["peaks"] if p["significant"]]


def peak_label(p):
    return p["label"] if p["label_matched"] else "unmatched"


def ranked_labels(r, k):
    """The labels of the first k significant peaks, padded with "none"."""
    sig = significant(r)[:k]
    return [peak_label(p) for p in sig] + ["none"] * (k - len(sig))
