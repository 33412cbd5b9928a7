# JPS + HVG from Python: read a map, plan one query, then a whole scenario on every core.
import sys

import numpy as np

import hvg

path = sys.argv[1] if len(sys.argv) > 1 else "data/Berlin_0_256.map"
grid = hvg.Grid.from_file(path)  # MovingAI .map, ROS map.yaml or PNG/PGM
r = hvg.plan(grid, (41, 156), (252, 233), planner="jps", post="hvg")
print(f"JPS {r.grid_length:.3f} -> HVG {r.length:.3f}, {len(r.path)} points, "
      f"|V_HVG| {r.post.hvg.graph_vertices}")

# The scenario's queries: start and goal are the cells' top-left corners (columns 4-7).
rows = [line.split("\t") for line in open(path + ".scen") if line.count("\t") >= 8]
starts = np.array([[int(c[4]), int(c[5])] for c in rows])
goals = np.array([[int(c[6]), int(c[7])] for c in rows])
batch = hvg.plan_many(grid, starts, goals, planner="jps", post="hvg", jobs=0)  # 0: every core
print(f"{int(batch.found.sum())} of {len(batch)} queries, final lengths "
      f"{np.nansum(batch.length):.1f} against {np.nansum(batch.grid_length):.1f} for JPS")
assert all(hvg.validate(grid, p) for p in batch.paths)
