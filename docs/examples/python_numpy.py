# A map made with numpy: a room with a wall and a door, a disc robot, and the errors hvg gives.
import numpy as np

import hvg

cells = np.zeros((40, 60), dtype=bool)  # blocked[y, x]: 40 rows (y), 60 columns (x)
cells[:, 30] = True                     # a wall at x = 30 ...
cells[15:25, 30] = False                # ... with a door in rows 15-24
grid = hvg.Grid(cells)
grid.set_blocked_rect(10, 5, 14, 30)    # a cupboard: cells x 10-14, y 5-30
robot = grid.inflated(1.5)              # cells closer than 1.5 to an obstacle are blocked

s = hvg.search(robot, (2, 35), (58, 2), planner="astar")
taut = hvg.hvg(robot, s.path)
check = hvg.validate(robot, taut.path)
print(f"A* {s.length:.3f} ({len(s.path)} points) -> HVG {taut.length:.3f} "
      f"({len(taut.path)} points), valid: {bool(check)}")
print("turning points:", taut.path[1:-1].tolist())

for bad in ([[2, 35], [58, 2]], [[2, 35], [np.nan, 2]], np.zeros((3, 3))):
    try:
        hvg.hvg(robot, bad)
    except hvg.Error as e:  # a ValueError; hvg.ArrayError for malformed arrays
        print(f"{type(e).__name__}: {e}")
