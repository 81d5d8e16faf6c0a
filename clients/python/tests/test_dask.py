"""run_survey on a dask.distributed LocalCluster: a glint.survey/1 document cut into shards
(`glint survey --shard i/N` on the workers, `glint survey merge` here) equals `glint survey` in
one process byte for byte; a list of scenarios equals running each locally, both through a
service and through the workers' local `glint`."""
import numpy as np
import pytest

import json

from conftest import ASSETS, GLINT_BIN, run_cli, small_scenario, small_survey
from glint_client import run_scenario_local, run_survey

distributed = pytest.importorskip("distributed")


def survey():
    out = []
    for k, pole in enumerate((20, 45, 70)):  # three tumbling poles, different seeds
        s = small_scenario(duration_s=40)
        s["attitude"]["elements"]["pole"]["beta_deg"] = pole
        s["render"]["seed"] = 10 + k
        out.append(s)
    return out


def same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if a[k].dtype == object:
            assert list(a[k]) == list(b[k]), k
        else:
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_run_survey_local_cluster(shared_server):
    spec = survey()
    local = [run_scenario_local(s, glint=GLINT_BIN, assets=ASSETS) for s in spec]
    assert not np.array_equal(local[0]["mag_V"], local[1]["mag_V"])  # the curves differ
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        via_service = run_survey(spec, client, service_url=shared_server.url)
        via_cli = run_survey({"scenarios": spec}, client, glint=GLINT_BIN, assets=ASSETS)
    for a, b, c in zip(local, via_service, via_cli):
        same(a, b)
        same(a, c)


def test_run_survey_shards_equal_one_run(tmp_path):
    survey = small_survey(curves=5)
    path = tmp_path / "survey.json"
    path.write_text(json.dumps(survey))
    run_cli("survey", str(path), "--out", str(tmp_path / "one"))
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        out = run_survey(survey, client, glint=GLINT_BIN, assets=ASSETS, shards=3, out_dir=str(tmp_path / "merged"))
    assert out["out_dir"] == str(tmp_path / "merged")
    assert out["summary"] == json.loads((tmp_path / "one" / "survey.json").read_text())
    for name in ("survey.csv", "survey.json", "histogram_dominant.csv", "histogram_second.csv", "histogram_dominant.png"):
        assert (tmp_path / "merged" / name).read_bytes() == (tmp_path / "one" / name).read_bytes(), name
    for i in range(5):  # every curve's spectrum, from whichever shard ran it
        stem = f"curve_{i:06d}"
        assert (tmp_path / "merged" / "spectra" / f"{stem}.csv").read_bytes() == \
            (tmp_path / "one" / "spectra" / f"{stem}.csv").read_bytes()


def test_run_survey_rejects_bad_spec():
    with pytest.raises(TypeError):
        run_survey("nope", None)
    with pytest.raises(TypeError):
        run_survey({"schema": "glint.scenario/1"}, None)
