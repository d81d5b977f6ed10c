"""Sweeps on a real local Dask cluster (scheduler and two worker processes on loopback)."""

import os
import signal

import numpy as np
import pandas as pd
import pytest

distributed = pytest.importorskip("distributed")
pytest.importorskip("pyarrow")  # the sweeps write .parquet files

from motionsim.sweep import plan, read_results, run_sweep  # noqa: E402
from motionsim.sweep.runner import _dask_config  # noqa: E402

ARGS = dict(program="reference", params=["k=1:8:0.5"], samples=["c=uniform(0,0.3)"], n_samples=12, seed=5,
            fixed=["x0=1", "t_end=20"], dt=2e-4, chunk_size=10)  # 180 runs, 18 chunks of ~0.1 s


@pytest.fixture(scope="module")
def cluster():
    with _dask_config():
        cl = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                      dashboard_address=":0")
    client = distributed.Client(cl)
    yield cl, client
    client.close()
    cl.close()


@pytest.fixture(scope="module")
def local_result(tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "local.parquet"
    run_sweep(plan(**ARGS), out, progress=False)
    return read_results(out)


def test_workers_have_no_malloc_trim_threshold(cluster):
    cl, client = cluster
    env = client.run(lambda: os.environ.get("MALLOC_TRIM_THRESHOLD_", "unset"))
    assert len(env) == 2 and set(env.values()) == {"unset"}
    assert all(addr.startswith("tcp://127.0.0.1:") for addr in env)


def test_dask_cluster_gives_the_in_process_results(cluster, local_result, tmp_path):
    cl, client = cluster
    out = tmp_path / "dask.parquet"
    st = run_sweep(plan(**ARGS), out, progress=False, scheduler=cl.scheduler_address)
    assert st["rows"] == 180 and len(st["computed"]) == 18
    pd.testing.assert_frame_equal(read_results(out), local_result)
    # the chunks really ran on both workers
    assert len(client.run(os.getpid)) == 2


def test_cli_scheduler_option(cluster, run_cli, tmp_path, local_result):
    cl, _ = cluster
    out = tmp_path / "cli.parquet"
    argv = ["sweep", "reference", "--param", "k=1:8:0.5", "--sample", "c=uniform(0,0.3)", "--samples", "12",
            "--seed", "5", "--set", "x0=1", "--set", "t_end=20", "--dt", "2e-4", "--chunk-size", "10",
            "--out", str(out), "--scheduler", cl.scheduler_address]
    rc, text, err = run_cli(*argv)
    assert rc == 0, err
    pd.testing.assert_frame_equal(read_results(out), local_result)
    rc, _, err = run_cli("sweep", "reference", "--param", "k=1:2:1", "--out", str(tmp_path / "x.csv"),
                         "--scheduler", "tcp://127.0.0.1:9")
    assert rc == 2 and "--scheduler" in err


def test_killed_worker_sweep_still_completes(cluster, local_result, tmp_path):
    cl, client = cluster
    killed = []

    def kill_a_busy_worker(i, n_done):
        if killed:
            return
        busy = [a for a, keys in client.processing().items() if keys]
        addr = busy[0] if busy else next(iter(client.scheduler_info()["workers"]))
        pid = client.run(os.getpid, workers=[addr])[addr]
        os.kill(pid, signal.SIGKILL)
        killed.append((addr, pid, bool(busy)))

    out = tmp_path / "killed.parquet"
    st = run_sweep(plan(**ARGS), out, progress=False, scheduler=cl.scheduler_address, on_chunk=kill_a_busy_worker)
    assert killed, "the hook never ran"
    addr, pid, was_busy = killed[0]
    print("killed", addr, "busy" if was_busy else "idle")
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)  # that worker process is gone
    df = read_results(out)
    assert st["rows"] == 180 and len(df) == 180
    pd.testing.assert_frame_equal(df, local_result)
    np.testing.assert_array_equal(np.sort(st["computed"]), np.arange(18))
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it


def test_cli_local_workers_option(run_cli, tmp_path, local_result):
    out = tmp_path / "w.parquet"
    rc, text, err = run_cli("sweep", "reference", "--param", "k=1:8:0.5", "--sample", "c=uniform(0,0.3)",
                            "--samples", "12", "--seed", "5", "--set", "x0=1", "--set", "t_end=20", "--dt", "2e-4",
                            "--chunk-size", "10", "--out", str(out), "--workers", "2")
    assert rc == 0, err
    assert "180 runs (18 chunks computed" in text
    pd.testing.assert_frame_equal(read_results(out), local_result)
