"""The route past one machine (docs/python.md): a scenario split into partitions, each planned
with plan_many on a Dask worker process, gathered in order, equals one in-process plan_many."""
import numpy as np
import pytest

import hvg

from conftest import read_scenario

distributed = pytest.importorskip("distributed")


def test_partitions_on_a_local_cluster_equal_one_plan_many(berlin, berlin_file):
    starts, goals, _ = read_scenario(f"{berlin_file}.scen", 600)
    expected = hvg.plan_many(berlin, starts, goals, "jps", "hvg")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster, \
            distributed.Client(cluster) as client:
        client.wait_for_workers(2)
        assert len(client.scheduler_info()["workers"]) == 2
        grid = client.scatter(berlin, broadcast=True)  # pickled once, as bits
        futures = [client.submit(hvg.plan_many, grid, s, g, "jps", "hvg", jobs=1)
                   for s, g in hvg.split(starts, goals, 6)]
        batch = hvg.PlanBatch.concat(client.gather(futures))
    np.testing.assert_array_equal(batch.found, expected.found)
    np.testing.assert_array_equal(batch.length, expected.length)
    np.testing.assert_array_equal(batch.path_offsets, expected.path_offsets)
    np.testing.assert_array_equal(batch.path_points, expected.path_points)
    assert batch.errors == expected.errors
