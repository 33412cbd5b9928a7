# A scenario planned on a Dask cluster: partitions of queries, each planned with plan_many on a
# worker, gathered in order. Run as is, it starts a LocalCluster of 2 worker processes; give a
# scheduler's address (tcp://host:8786) to use a real cluster instead.
import sys

import numpy as np
from dask.distributed import Client, LocalCluster

import hvg


def plan_on_cluster(client, grid, starts, goals, parts, planner="jps", post="hvg"):
    """plan_many over `parts` partitions on the cluster's workers, concatenated in query order."""
    shared = client.scatter(grid, broadcast=True)  # the grid travels once per worker, as bits
    futures = [client.submit(hvg.plan_many, shared, s, g, planner, post, jobs=0)
               for s, g in hvg.split(starts, goals, parts)]
    return hvg.PlanBatch.concat(client.gather(futures))


def main(address=None, path="data/Berlin_0_256.map"):
    grid = hvg.Grid.from_file(path)
    rows = [line.split("\t") for line in open(path + ".scen") if line.count("\t") >= 8]
    starts = np.array([[int(c[4]), int(c[5])] for c in rows])
    goals = np.array([[int(c[6]), int(c[7])] for c in rows])
    if address is None:
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=None, silence_logs=40) as cluster, \
                Client(cluster) as client:
            client.wait_for_workers(2)
            batch = plan_on_cluster(client, grid, starts, goals, parts=8)
            workers = len(client.scheduler_info()["workers"])
    else:
        with Client(address) as client:
            batch = plan_on_cluster(client, grid, starts, goals, parts=64)
            workers = len(client.scheduler_info()["workers"])
    alone = hvg.plan_many(grid, starts, goals, "jps", "hvg")
    same = (np.array_equal(batch.path_points, alone.path_points)
            and np.array_equal(batch.path_offsets, alone.path_offsets)
            and np.array_equal(batch.length, alone.length, equal_nan=True)
            and batch.errors == alone.errors)
    print(f"{len(batch)} queries on {workers} workers; equal to one in-process plan_many: {same}")
    return same


if __name__ == "__main__":
    sys.exit(0 if main(*sys.argv[1:]) else 1)
