#!/usr/bin/env python3
"""True error of the goes8_fig6_4 render budget, measured against a high-sample reference.

For a few poles of the survey and a few epochs spread over its window, renders each epoch
with the survey's settings under several seeds and once with a fixed high budget, and prints
the relative error |I - I_ref| / I_ref of the V intensity per epoch (true error in the sense of
the renderer's glint issue: against an unbiased reference, not the reported sigma).
Usage: python3 bench/survey/true_error.py build/bin/glint assets/surveys/goes8_fig6_4.json
"""
import csv, json, math, os, subprocess, sys, tempfile, time

glint, survey_path = sys.argv[1], sys.argv[2]
# Reference: adaptive to 0.3% from a 64-spp pilot (a fixed budget leaves glint epochs at ~15%).
ref_render = json.loads(os.environ.get("REF_RENDER", '{"spp": 64, "target_noise": 0.003, "max_spp": 65536}'))
test_render = json.loads(os.environ.get("TEST_RENDER", "{}"))  # overrides of the survey's render budget
seeds = [11, 12, 13, 14]
survey = json.load(open(survey_path))
base = survey["base"]
# Poles: three well-separated Fibonacci points of the 400 (as the survey uses them).
def fib(i, n):
    z = 1 - (2 * i + 1) / n
    return (math.fmod(137.50776405003785 * i, 360.0), math.degrees(math.asin(z)))
poles = [fib(i, 400) for i in (37, 171, 305)]
epochs = 8
span = base["time"]["duration_s"]


def run(scenario, out):
    path = os.path.join(out, "s.json")
    json.dump(scenario, open(path, "w"))
    subprocess.run([glint, "-q", "simulate", path, "--out", out], check=True)
    with open(os.path.join(out, "lightcurve.csv")) as f:
        rows = list(csv.DictReader(f))
    return ([float(r["intensity_V_m2"]) if r["intensity_V_m2"] else float("nan") for r in rows],
            [float(r["intensity_V_sigma_m2"]) if r["intensity_V_sigma_m2"] else float("nan") for r in rows])


errors, sigmas, test_s = [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for k, (ra, dec) in enumerate(poles):
        sc = json.loads(json.dumps(base))
        sc["attitude"]["elements"]["pole"] = {"ra_deg": ra, "dec_deg": dec}
        sc["time"]["cadence_s"] = span / (epochs - 1)
        sc["render"].update(test_render)
        ref = dict(sc, render=dict(sc["render"], seed=99, **ref_render))
        d = os.path.join(tmp, f"ref{k}"); os.makedirs(d)
        cache = os.environ.get("REF_CACHE")
        key = json.dumps([ref["attitude"]["elements"]["pole"], ref["render"], epochs])
        store = json.load(open(cache)) if cache and os.path.exists(cache) else {}
        if key in store:
            i_ref, s_ref = store[key]
        else:
            i_ref, s_ref = run(ref, d)
            if cache:
                store[key] = [i_ref, s_ref]
                json.dump(store, open(cache, "w"))
        sigmas.extend(b / a for a, b in zip(i_ref, s_ref) if a > 0)
        for s in seeds:
            d = os.path.join(tmp, f"p{k}s{s}"); os.makedirs(d)
            sc["render"]["seed"] = s
            t0 = time.time()
            i, _ = run(sc, d)
            test_s.append(time.time() - t0)
            if os.environ.get("VERBOSE"):
                print(f"pole {k} seed {s}: " + " ".join(f"{a / b - 1:+.3f}" for a, b in zip(i, i_ref)))
            for a, b in zip(i, i_ref):
                if b > 0 and not math.isnan(a):
                    errors.append(abs(a - b) / b)
errors.sort()
n = len(errors)
rms = math.sqrt(sum(e * e for e in errors) / n)
print(f"test render {json.dumps(dict(base['render'], **test_render))}: {sum(test_s) / len(test_s) / epochs * 1e3:.0f} ms/epoch incl. start-up")
print(f"epochs x seeds: {n}; reference {json.dumps(ref_render)}, its reported 1-sigma: median {sorted(sigmas)[len(sigmas) // 2]:.4f}, max {max(sigmas):.4f}")
print(f"true relative error: rms {rms:.4f}, median {errors[n // 2]:.4f}, 90% {errors[int(0.9 * n)]:.4f}, max {errors[-1]:.4f}")
