"""``motionsim rocket dispersion --scheduler``: the study's batches on a real local Dask cluster give
the landings of the in-process run."""

import json

import pytest

distributed = pytest.importorskip("distributed")

from motionsim.sweep.runner import _dask_config  # noqa: E402


@pytest.fixture(scope="module")
def cluster():
    with _dask_config():
        cl = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                      dashboard_address=":0")
    client = distributed.Client(cl)
    yield cl
    client.close()
    cl.close()


def test_dispersion_on_a_dask_cluster_gives_the_local_landings(cluster, run_cli, tmp_path):
    args = ["rocket", "dispersion", "--samples", "600", "--seed", "9", "--wind", "3", "--json"]
    rc, here, err = run_cli(*args, "--out", str(tmp_path / "here.csv"))
    assert rc == 0, err
    rc, there, err = run_cli(*args, "--scheduler", cluster.scheduler_address, "--out", str(tmp_path / "there.csv"))
    assert rc == 0, err
    assert json.loads(there) == json.loads(here)
    assert (tmp_path / "there.csv").read_text() == (tmp_path / "here.csv").read_text()


def test_no_scheduler_there_is_one_line(run_cli):
    rc, out, err = run_cli("rocket", "dispersion", "--samples", "3", "--scheduler", "tcp://127.0.0.1:9")
    assert rc == 2 and "--scheduler" in err and len(err.strip().splitlines()) == 1
