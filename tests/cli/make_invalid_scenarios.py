#!/usr/bin/env python3
"""Writes the malformed-scenario corpus used by test_validate.sh: one file per defect, and
expect.tsv mapping each file to the JSON pointer (or text) its error message must name.
Run from this folder; the outputs are committed."""
import copy, json, os

L1 = "1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468"
L2 = "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696"
BASE = {
    "schema": "glint.scenario/1",
    "name": "cli-test",
    "object": {"model": "sphere"},
    "orbit": {"tle": [L1, L2]},
    "observer": {"lat_deg": 33.9849, "lon_deg": -107.1894, "alt_m": 3230},
    "time": {"start_utc": "2005-04-20T05:00:00Z", "duration_s": 60, "cadence_s": 10},
    "attitude": {"model": "torque_free", "q0": [1, 0, 0, 0], "omega0_radps": [0, 0, 0.01]},
    "render": {"bands": ["V"], "spp": 4, "resolution": 16},
}

def edit(path, value=None, delete=False):
    doc = copy.deepcopy(BASE)
    node = doc
    for k in path[:-1]:
        node = node[k]
    if delete:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return doc

cases = {
    "unknown_top_key": (edit(["colour"], "red"), "/colour"),
    "unknown_time_key": (edit(["time", "cadense_s"], 5), "/time/cadense_s"),
    "wrong_schema": (edit(["schema"], "glint.scenario/9"), "/schema"),
    "missing_schema": (edit(["schema"], delete=True), "/schema"),
    "missing_orbit": (edit(["orbit"], delete=True), "/orbit"),
    "model_not_string": (edit(["object", "model"], 42), "/object/model"),
    "negative_cadence": (edit(["time", "cadence_s"], -5), "/time/cadence_s"),
    "zero_cadence": (edit(["time", "cadence_s"], 0), "/time/cadence_s"),
    "cadence_gt_duration": (edit(["time", "cadence_s"], 120), "/time/cadence_s"),
    "bad_date": (edit(["time", "start_utc"], "2005-02-30T05:00:00Z"), "/time/start_utc"),
    "date_no_z": (edit(["time", "start_utc"], "2005-04-20T05:00:00"), "/time/start_utc"),
    "date_garbage": (edit(["time", "start_utc"], "yesterday"), "/time/start_utc"),
    "lat_out_of_range": (edit(["observer", "lat_deg"], 95), "/observer/lat_deg"),
    "site_and_latlon": (edit(["observer", "site"], "mro"), "/observer/lat_deg"),
    "tle_one_line": (edit(["orbit", "tle"], [L1]), "/orbit/tle"),
    "tle_not_strings": (edit(["orbit", "tle"], [1, 2]), "/orbit/tle/0"),
    "tle_and_state": (edit(["orbit", "state"], {"epoch_utc": "2005-04-20T00:00:00Z", "r_gcrs_m": [7e6, 0, 0], "v_gcrs_mps": [0, 7500, 0]}), "/orbit"),
    "state_inside_earth": (edit(["orbit"], {"state": {"epoch_utc": "2005-04-20T00:00:00Z", "r_gcrs_m": [7000, 0, 0], "v_gcrs_mps": [0, 7.5, 0]}}), "/orbit/state/r_gcrs_m"),
    "attitude_unknown_model": (edit(["attitude", "model"], "spinning"), "/attitude/model"),
    "spp_zero": (edit(["render", "spp"], 0), "/render/spp"),
    "spp_fraction": (edit(["render", "spp"], 2.5), "/render/spp"),
    "resolution_negative": (edit(["render", "resolution"], -64), "/render/resolution"),
    "bands_empty": (edit(["render", "bands"], []), "/render/bands"),
    "bands_duplicate": (edit(["render", "bands"], ["V", "V"]), "/render/bands/1"),
    "target_noise_one": (edit(["render", "target_noise"], 1.0), "/render/target_noise"),
    "inertia_not_spd": (edit(["object", "inertia_kgm2"], [[1, 0, 0], [0, -2, 0], [0, 0, 3]]), "/object/inertia_kgm2"),
    "inertia_asymmetric": (edit(["object", "inertia_kgm2"], [[1, 0.5, 0], [0, 2, 0], [0, 0, 3]]), "/object/inertia_kgm2"),
    "exposure_too_long": (edit(["time", "exposure_s"], 30), "/time/exposure_s"),
    "epochs_not_increasing": (edit(["time"], {"epochs_utc": ["2005-04-20T05:00:00Z", "2005-04-20T04:00:00Z"]}), "/time/epochs_utc/1"),
    "articulation_bad_law": (edit(["object", "articulation"], {"solar_array": {"law": "wobble"}}), "/object/articulation/solar_array/law"),
    "tle_bad_checksum": (edit(["orbit", "tle"], [L1[:-1] + "9", L2]), "/orbit/tle"),
    "tle_shifted_columns": (edit(["orbit", "tle"], [L1, " " + L2[:-1]]), "/orbit/tle"),
    "tle_eccentricity_letters": (edit(["orbit", "tle"], [L1, L2[:26] + "00x2807" + L2[33:]]), "/orbit/tle"),
    "unknown_site": (edit(["observer"], {"site": "Atlantis"}), "/observer/site"),
    "unknown_band": (edit(["render", "bands"], ["V", "Q"]), "/render/bands/1"),
    "unknown_model": (edit(["object", "model"], "hubble"), "/object/model"),
    "unknown_joint": (edit(["object", "articulation"], {"wing": {"law": "sun_tracking"}}), "/object/articulation/wing"),
    "attitude_missing_omega": (edit(["attitude"], {"model": "torque_free", "q0": [1, 0, 0, 0]}), "/attitude"),
    "attitude_unknown_key": (edit(["attitude", "spin"], 3), "/attitude/spin"),
}

os.makedirs("invalid", exist_ok=True)
with open("invalid/expect.tsv", "w") as tsv:
    for name, (doc, pointer) in sorted(cases.items()):
        with open(f"invalid/{name}.json", "w") as f:
            json.dump(doc, f, indent=2)
        tsv.write(f"{name}.json\t{pointer}\n")
    # Syntax errors cannot be made with json.dump.
    with open("invalid/bad_json_trailing_comma.json", "w") as f:
        f.write(json.dumps(BASE, indent=2)[:-2] + ",\n}\n")
    tsv.write("bad_json_trailing_comma.json\tnot valid JSON\n")
    with open("invalid/bad_json_truncated.json", "w") as f:
        f.write(json.dumps(BASE, indent=2)[:120])
    tsv.write("bad_json_truncated.json\tnot valid JSON\n")
    with open("invalid/top_level_array.json", "w") as f:
        f.write("[1, 2, 3]\n")
    tsv.write("top_level_array.json\texpected an object\n")

os.makedirs("valid", exist_ok=True)
with open("valid/minimal.json", "w") as f:
    json.dump(BASE, f, indent=2)
