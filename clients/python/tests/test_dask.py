"""run_survey on a dask.distributed LocalCluster equals running each scenario locally, both
through a service and through the workers' local `glint`."""
import numpy as np
import pytest

from conftest import ASSETS, GLINT_BIN, small_scenario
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


def test_run_survey_rejects_bad_spec():
    with pytest.raises(TypeError):
        run_survey("nope", None)
    with pytest.raises(NotImplementedError):
        run_survey({"schema": "glint.survey/1"}, None)
