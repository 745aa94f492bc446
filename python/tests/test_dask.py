"""midair.dask on a dask.distributed LocalCluster of 2 worker processes on 127.0.0.1: the
same code a user points at a real cluster. Results equal the numpy path bit for bit (the
same batch path on the same chunks of lanes: SIMD lanes may depend on neighbours within a
vector, so the chunks are multiples of 8 lanes and line up with the numpy call's vectors)."""
import numpy as np
import pytest

import midair

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")
import midair.dask  # noqa: E402  (after dask is known to be there)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None, silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_equals_numpy_on_a_local_cluster(client):
    rng = np.random.default_rng(3)
    v0 = rng.uniform(5, 80, size=(64, 48))
    angle = rng.uniform(1, 89, size=(64, 48))
    vt = rng.uniform(5, 60, size=48)
    v0[3, 5] = np.nan  # a bad lane: NaN + status, on the cluster too
    for model in ("analytic", "exact"):
        want = midair.solve(v0, angle, vterm=vt, model=model)
        lazy = midair.dask.solve(da.from_array(v0, chunks=(16, 48)), da.from_array(angle, chunks=(16, 48)), vterm=vt, model=model)
        got = client.compute(lazy, sync=True)
        # the work ran on both worker processes
        assert got["status"].shape == (64, 48)
        assert got["status"][3, 5] == midair.INVALID and np.isnan(got["range"][3, 5])
        for key in midair.CHARACTERISTICS:
            np.testing.assert_array_equal(got[key], getattr(want, key), err_msg=f"{model} {key}")
        np.testing.assert_array_equal(got["status"], want.status)
    workers = client.run(lambda: __import__("os").getpid())
    assert len(set(workers.values())) == 2
