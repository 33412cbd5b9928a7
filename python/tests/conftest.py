"""Shared fixtures: the source tree's bundled map and the shared MovingAI maps (skipped when the
folder is missing), found through the environment the ctest sets (python/CMakeLists.txt)."""
import os
import pathlib

import numpy as np
import pytest

import hvg

SOURCE = pathlib.Path(os.environ.get("HVG_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED = pathlib.Path(os.environ.get("HVG_SHARED_MAPS_DIR", SOURCE.parent / "shared" / "maps"))


@pytest.fixture(scope="module")
def source_dir():
    return SOURCE


@pytest.fixture(scope="module")
def berlin_file():
    return SOURCE / "data" / "Berlin_0_256.map"


@pytest.fixture(scope="module")
def berlin(berlin_file):
    return hvg.Grid.from_file(str(berlin_file))


@pytest.fixture(scope="module")
def shared_maps():
    if not (SHARED / "street").is_dir():
        pytest.skip(f"no shared maps at {SHARED}")
    return SHARED


def read_scenario(path, limit=None):
    """(starts, goals, octile) of a MovingAI scenario: the cells' top-left lattice points."""
    rows = []
    with open(path) as f:
        for line in f:
            cols = line.split("\t")
            if len(cols) >= 9:
                rows.append([int(cols[4]), int(cols[5]), int(cols[6]), int(cols[7]), float(cols[8])])
    a = np.array(rows[:limit])
    return a[:, 0:2].astype(np.int64), a[:, 2:4].astype(np.int64), a[:, 4]


def random_grid(width, height, density, seed):
    rng = np.random.default_rng(seed)
    return rng.random((height, width)) < density


def random_free_points(grid, n, seed):
    """n lattice points touching a free cell of grid, uniformly drawn."""
    rng = np.random.default_rng(seed)
    blocked = grid.blocked
    h, w = blocked.shape
    out = []
    while len(out) < n:
        x, y = int(rng.integers(0, w + 1)), int(rng.integers(0, h + 1))
        cells = [(x - 1, y - 1), (x, y - 1), (x - 1, y), (x, y)]
        if any(0 <= cx < w and 0 <= cy < h and not blocked[cy, cx] for cx, cy in cells):
            out.append((x, y))
    return np.array(out, dtype=np.int64)
