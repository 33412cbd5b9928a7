# A picture of a map, A*'s grid path and HVG's tautened path, with matplotlib.
import sys

import matplotlib

matplotlib.use("Agg")  # no window: write a file
import matplotlib.pyplot as plt

import hvg

path = sys.argv[1] if len(sys.argv) > 1 else "data/Berlin_0_256.map"
out = sys.argv[2] if len(sys.argv) > 2 else "hvg-python.png"
grid = hvg.Grid.from_file(path)
r = hvg.plan(grid, (41, 156), (252, 233), planner="astar", post="hvg")

fig, ax = plt.subplots(figsize=(6, 6))
# Row 0 (y = 0) at the top; the extent puts cell (x, y) on [x, x+1] x [y, y+1].
ax.imshow(grid.blocked, cmap="Greys", extent=(0, grid.width, grid.height, 0),
          interpolation="nearest")
ax.plot(*r.grid_path.T, color="tab:orange", lw=1.2, label=f"A* {r.grid_length:.1f}")
ax.plot(*r.path.T, color="tab:blue", lw=1.8, marker="o", ms=3, label=f"A* + HVG {r.length:.1f}")
ax.set_title(f"{path.split('/')[-1]}: {len(r.grid_path)} grid points -> {len(r.path)}")
ax.legend(loc="lower left")
fig.savefig(out, dpi=100, bbox_inches="tight")
print("picture", out)
