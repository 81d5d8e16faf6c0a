#!/usr/bin/env python3
"""Time to a true 1% error on the all-Lambertian GOES 8 mesh: Glint against Mitsuba 3 (issue #12).

Both renderers see the same scene: the GOES 8 mesh at its default pose, every surface a
one-sided Lambertian reflector of albedo 0.5, lit by the Sun (irradiance 1 normal to it),
seen orthographically through Glint's own frame (same axes, extent and pixel grid), paths of
up to 4 surface interactions (Mitsuba max_depth 5), 2 threads. The quantity is the total
intensity I = sum over pixels of radiance x pixel area [m^2 per unit irradiance].

For each renderer and view: an unbiased reference (the mean of many high-sample renders with
seeds disjoint from the judged ones), then for each judged setting the true rms relative error
over N seeds (reference noise removed), the mean render time, and the time to a true 1%,
t x (err / 1%)^2. Mitsuba is run with scalar_rgb and every sampler it has; its best setting
per view is compared with Glint's best. Also printed: the time at which each side reaches a true
1%, interpolated between the two measured budgets that bracket it (no extrapolation). A benchmark, not a test: figures only.

Mitsuba differs from Glint in two ways that do not matter here: its Sun is a directional
(point) light, Glint's a 0.27 deg disk (for Lambertian surfaces only penumbrae differ), and it
samples pixels where Glint samples the projected area (that is the point of the comparison).

Usage (from the repository root, after building bench_lambert_goes):
    python3 -m venv .venv-mitsuba && .venv-mitsuba/bin/pip install -r bench/mitsuba/requirements.txt
    .venv-mitsuba/bin/python bench/mitsuba/compare_lambert_goes.py [--build build] [--seeds 16]
        [--views 0,1,2,3,4] [--glint-json FILE] [--resolution R]
        # FILE: a saved `bench_lambert_goes glint` output; R: both frames (default 64)
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import drjit as dr
import mitsuba as mi
import numpy as np

SAMPLERS = ["independent", "stratified", "multijitter", "orthogonal", "ldsampler"]


def load_scene(scene_dir, meta, view, sampler, spp):
    cam = view["camera"]
    u, v, w = (mi.ScalarVector3f(cam[k]) for k in ("u", "v", "w"))
    W, H, p = cam["width"], cam["height"], cam["pixel_m"]
    # Frame centre on the ray-origin plane; local x -> -u, y -> v, z -> -w (right-handed).
    # Mitsuba's orthographic film spans x in [-1, 1], y in [-1/aspect, 1/aspect] before to_world.
    c = u * (cam["u0"] + 0.5 * W * p) + v * (cam["v0"] - 0.5 * H * p) + w * cam["depth_m"]
    s = 0.5 * W * p
    m = mi.ScalarTransform4f(
        [[-u[0] * s, v[0] * s, -w[0], c[0]], [-u[1] * s, v[1] * s, -w[1], c[1]], [-u[2] * s, v[2] * s, -w[2], c[2]],
         [0, 0, 0, 1]])
    scene = {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 5},
        "sensor": {
            "type": "orthographic", "to_world": m, "near_clip": 1e-4, "far_clip": 1e5,
            "film": {"type": "hdrfilm", "width": W, "height": H, "rfilter": {"type": "box"},
                     "pixel_format": "rgb", "component_format": "float32"},
            "sampler": {"type": sampler, "sample_count": spp},
        },
        "sun": {"type": "directional", "direction": [-x for x in view["sun_dir_body"]],
                "irradiance": {"type": "rgb", "value": [1.0, 1.0, 1.0]}},
    }
    bsdf = {"type": "diffuse", "reflectance": {"type": "rgb", "value": [meta["albedo"]] * 3}}
    for i, part in enumerate(meta["parts"]):
        scene[f"part_{i}"] = {"type": "ply", "filename": os.path.join(scene_dir, part["file"]),
                              "face_normals": not part["vertex_normals"], "bsdf": bsdf}
    return mi.load_dict(scene), p * p


def intensity(scene, pixel_area, spp, seed):
    t0 = time.perf_counter()
    img = mi.render(scene, spp=spp, seed=seed)
    t = time.perf_counter() - t0
    total = float(np.array(img)[..., :3].mean(axis=-1).sum()) * pixel_area
    return total, t


def mitsuba_view(scene_dir, meta, view, seeds, ref_seeds, ref_spp, judged_spp, ref_sampler):
    ref_scene, pa = load_scene(scene_dir, meta, view, ref_sampler, ref_spp)
    vals = [intensity(ref_scene, pa, ref_spp, 1_000_000 + r)[0] for r in range(ref_seeds)]
    ref = sum(vals) / len(vals)
    ref_rel_se = math.sqrt(max(0.0, sum((x - ref) ** 2 for x in vals) / (len(vals) - 1) / len(vals))) / ref
    runs = []
    for sampler in SAMPLERS:
        for spp in judged_spp:
            scene, pa = load_scene(scene_dir, meta, view, sampler, spp)
            intensity(scene, pa, spp, 999_999)  # warm-up (kernel/thread start), not timed
            e2, ts = 0.0, 0.0
            for k in range(seeds):
                x, t = intensity(scene, pa, spp, k)
                e2 += (x / ref - 1) ** 2
                ts += t
            err = math.sqrt(max(0.0, e2 / seeds - ref_rel_se ** 2))
            ms = 1e3 * ts / seeds
            # an error not above twice the reference's own noise is not measured: left out of "best"
            runs.append({"sampler": sampler, "spp": spp, "true_rel_err": err, "ms": ms,
                         "time_to_1pct_ms": ms * (err / 0.01) ** 2 if e2 / seeds > 4 * ref_rel_se ** 2 else float("inf")})
    return {"reference_m2": ref, "reference_rel_se": ref_rel_se, "runs": runs}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--ref-seeds", type=int, default=32)
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--spp", default="1,4,16,64,256,1024")
    ap.add_argument("--ref-sampler", default="multijitter",
                    help="Mitsuba's reference sampler (any is unbiased over seeds; multijitter converges fastest here)")
    ap.add_argument("--views", default="0,1,2,3,4")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--glint-json", help="saved output of `bench_lambert_goes glint` (else it is run)")
    ap.add_argument("--glint-spp", default="2,4,16,64,256", help="Glint's fixed-spp settings")
    ap.add_argument("--glint-targets", default="0.002,0.001,0.0005,0.0002,0.0001,0.00005,0.000025",
                    help="Glint's adaptive settings (target relative sigma; down to where the error is a few "
                         "times the reference's, as for Mitsuba's largest spp)")
    ap.add_argument("--glint-pilot", default="2", help="pilot spp of Glint's adaptive settings")
    ap.add_argument("--resolution", type=int, default=64,
                    help="pixels on the frame's longer side, both renderers (smaller: errors nearer 1%%)")
    ap.add_argument("--out", help="write both sides' figures to this JSON file")
    a = ap.parse_args()
    mi.set_variant("scalar_rgb")
    mi.set_log_level(mi.LogLevel.Error)  # (the samplers warn of every rounded sample count)
    dr.set_thread_count(a.threads)
    exe = os.path.join(a.build, "bench", "bench_lambert_goes")
    scene_dir = tempfile.mkdtemp(prefix="glint_mitsuba_")
    subprocess.run([exe, "export", scene_dir, "--resolution", str(a.resolution)], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(scene_dir, "views.json")) as f:
        meta = json.load(f)
    if a.glint_json:
        with open(a.glint_json) as f:
            glint = json.load(f)
    else:
        out = subprocess.run([exe, "glint", "--threads", str(a.threads), "--seeds", str(a.seeds),
                              "--resolution", str(a.resolution), "--spp", a.glint_spp, "--targets", a.glint_targets,
                              "--pilot", a.glint_pilot], check=True,
                             capture_output=True, text=True).stdout
        glint = json.loads(out)
    views = [int(x) for x in a.views.split(",")]
    judged = [int(x) for x in a.spp.split(",")]
    result = []
    print(f"{'view':>4} {'phase':>6} | {'I_ref glint':>11} {'I_ref mitsuba':>13} {'diff %':>7} | "
          f"{'glint best t1% ms':>17} {'mitsuba best t1% ms':>19} {'ratio':>6}  (mitsuba best setting)")
    for i in views:
        view = meta["views"][i]
        m = mitsuba_view(scene_dir, meta, view, a.seeds, a.ref_seeds, a.ref_spp, judged, a.ref_sampler)
        g = next(v for v in glint["views"] if v["view"] == i)
        gb = min(g["runs"], key=lambda r: r["time_to_1pct_ms"])
        mb = min(m["runs"], key=lambda r: r["time_to_1pct_ms"])
        diff = 100 * (g["reference_m2"] / m["reference_m2"] - 1)
        ratio = gb['time_to_1pct_ms'] / mb['time_to_1pct_ms'] if mb['time_to_1pct_ms'] > 0 else float("nan")
        print(f"{i:>4} {view['phase_deg']:6.1f} | {g['reference_m2']:11.5g} {m['reference_m2']:13.5g} {diff:7.3f} | "
              f"{gb['time_to_1pct_ms']:17.3f} {mb['time_to_1pct_ms']:19.3f} {ratio:6.3f}"
              f"  ({mb['sampler']} spp {mb['spp']}; glint spp {gb['spp']})", flush=True)
        for r in m["runs"]:
            print(f"       mitsuba {r['sampler']:>11} spp {r['spp']:>4}: err {100 * r['true_rel_err']:.3f}% "
                  f"{r['ms']:.2f} ms -> t1% {r['time_to_1pct_ms']:.2f} ms", flush=True)
        result.append({"view": i, "phase_deg": view["phase_deg"], "glint": g, "mitsuba": m})
    def best(runs):
        return min(x["time_to_1pct_ms"] for x in runs)

    def interpolated(runs):
        """The time at which a series (one sampler) reaches a true 1%: log-log interpolation
        between the two budgets that bracket it; no extrapolation. A series whose smallest
        budget is already below 1% gives that budget's time, flagged as an upper bound."""
        series = {}
        for x in runs:
            series.setdefault(x.get("sampler", "glint"), []).append(x)
        out = []
        for name, xs in series.items():
            xs = sorted(xs, key=lambda x: x["ms"])
            if xs[0]["true_rel_err"] <= 0.01:
                out.append((xs[0]["ms"], True, name))
                continue
            for a, b in zip(xs, xs[1:]):
                if a["true_rel_err"] > 0.01 >= b["true_rel_err"] and b["true_rel_err"] > 0:
                    f = math.log(a["true_rel_err"] / 0.01) / math.log(a["true_rel_err"] / b["true_rel_err"])
                    out.append((math.exp(math.log(a["ms"]) + f * math.log(b["ms"] / a["ms"])), False, name))
                    break
        return min(out) if out else (float("nan"), False, "none")

    def direct(runs):  # the cheapest measured setting whose true error is <= 1% (no extrapolation)
        ok = [x["ms"] for x in runs if x["true_rel_err"] <= 0.01]
        return min(ok) if ok else float("nan")

    ratios = sorted(best(r["glint"]["runs"]) / best(r["mitsuba"]["runs"]) for r in result)
    print(f"glint / mitsuba time to a true 1% (t x (err/1%)^2, best setting each): median "
          f"{ratios[len(ratios) // 2]:.3f}, range {ratios[0]:.3f} - {ratios[-1]:.3f} over {len(ratios)} views")
    print("cheapest measured render with a true error <= 1% (ms): " + ", ".join(
        f"view {r['view']}: glint {direct(r['glint']['runs']):.2f} / mitsuba {direct(r['mitsuba']['runs']):.2f}"
        for r in result))
    print("time to a true 1% interpolated between measured budgets (ms; '<=' the smallest budget was already "
          "below 1%): " + ", ".join(
        f"view {r['view']}: glint {'<=' if gi[1] else ''}{gi[0]:.3f} / mitsuba {'<=' if mi_[1] else ''}{mi_[0]:.3f} "
        f"({mi_[2]}) = {gi[0] / mi_[0]:.2f}"
        for r in result for gi, mi_ in [(interpolated(r["glint"]["runs"]), interpolated(r["mitsuba"]["runs"]))]))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
