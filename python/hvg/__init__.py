"""hvg: tauten grid paths into Euclidean-shortest ones with the Homotopic Visibility Graph.

Maps are hvg.Grid objects (from numpy arrays or map files); points are (x, y) with x to the
right and y down the rows of the map (row 0 is y = 0): cell (x, y) is the square
[x, x+1] x [y, y+1], and searches join lattice points (cell corners). Paths are (N, 2) float64
numpy arrays. Every long call releases the GIL. Errors are hvg.Error (a ValueError) and its
subclasses hvg.ParseError and hvg.ArrayError. See docs/python.md.
"""
from __future__ import annotations

import dataclasses
from typing import List, Optional, Sequence

import numpy as np

from ._hvg import (
    ArrayError,
    Error,
    Frame,
    Grid,
    ParseError,
    is_any_angle_search,
    post_processor_names,
    search_names,
)
from . import _hvg

for _name in ("ArrayError", "Error", "Frame", "Grid", "ParseError"):
    getattr(_hvg, _name).__module__ = "hvg"  # shown as hvg.Error, not hvg._hvg.Error

__all__ = [
    "ArrayError", "Error", "Frame", "Grid", "ParseError", "HvgStats", "HvgPlusStats",
    "PathCheck", "PlanBatch", "PlanResult", "PostProcessor", "PostResult", "Search",
    "SearchResult", "hvg", "hvgplus", "is_any_angle_search", "plan", "plan_many",
    "post_processor_names", "postprocess", "search", "search_names", "split", "validate",
]


@dataclasses.dataclass
class HvgStats:
    """What one HVG run did: sizes of its graph, its tests and its phase times (microseconds)."""

    input_points: int
    scan_origins: int
    path_corners: int
    horizontal_corners: int
    vertical_corners: int
    graph_vertices: int
    edges_tested: int
    edges_kept: int
    edges_shadowed: int
    edges_hidden: int
    expanded: int
    candidates: int
    table_micros: float
    scans_from_tables: bool
    scan_micros: float
    graph_micros: float
    search_micros: float
    total_micros: float
    returned_input: bool
    graph_length: float
    output_rejected: bool
    stopped: bool


@dataclasses.dataclass
class HvgPlusStats:
    """What hvgplus did beyond HVG: its exact search's corridor, length and time."""

    hvg_length: float
    corridor_length: float
    corridor: int
    corridor_cells: int
    corridor_expanded: int
    corridor_micros: float
    improved: bool


@dataclasses.dataclass
class SearchResult:
    """A search's answer: found is False when no path joins the points (not an error)."""

    found: bool
    path: np.ndarray  # (N, 2) float64 lattice points; empty when not found
    length: float  # nan when not found
    expanded: int
    generated: int
    line_of_sight_tests: int
    micros: float


@dataclasses.dataclass
class PostResult:
    """A post-processor's output: a valid path with the input's ends, never longer."""

    path: np.ndarray  # (N, 2) float64
    length: float
    input_length: float
    micros: float
    hvg: Optional[HvgStats] = None  # hvg and hvgplus
    plus: Optional[HvgPlusStats] = None  # hvgplus

    @classmethod
    def _from(cls, d: dict) -> "PostResult":
        d = dict(d)
        d["hvg"] = HvgStats(**d["hvg"]) if d["hvg"] is not None else None
        d["plus"] = HvgPlusStats(**d["plus"]) if d["plus"] is not None else None
        return cls(**d)


@dataclasses.dataclass
class PathCheck:
    """validate()'s verdict: truthy when valid; message says which segment breaks which rule."""

    valid: bool
    message: str

    def __bool__(self) -> bool:
        return self.valid


@dataclasses.dataclass
class PlanResult:
    """One query planned: the search's path (grid_path) and the post-processed one (path)."""

    found: bool
    path: np.ndarray
    length: float
    grid_path: Optional[np.ndarray]
    grid_length: float
    search_micros: float
    post_micros: float
    error: str = ""  # plan_many: why the query failed ("" when it ran)
    search: Optional[SearchResult] = None  # plan(): the whole search result
    post: Optional[PostResult] = None  # plan(): the whole post-processing result


class Search:
    """A search bound to one grid, reusable across queries (it keeps its memory).

    planner is one of search_names(); weight is wastar's."""

    def __init__(self, grid: Grid, planner: str = "jps", weight: float = 3.0):
        self._search = _hvg._Search(grid, planner, weight)

    @property
    def name(self) -> str:
        return self._search.name

    @property
    def grid(self) -> Grid:
        return self._search.grid

    def search(self, start: Sequence[int], goal: Sequence[int]) -> SearchResult:
        """The path from lattice point start to goal; hvg.Error if one is outside the map or
        touches no free cell."""
        return SearchResult(**self._search.search(start, goal))


class PostProcessor:
    """A post-processor by name (post_processor_names()), reusable across paths and grids: the
    HVG engine of hvg and hvgplus keeps its threads.

    threads: HVG's threads (0 = all cores; results do not depend on it). validate_input=False
    trusts the caller's path (hvg, hvgplus). corridor: hvgplus's search area (-1 automatic,
    0 the whole map, > 0 a corridor of that radius in cells)."""

    def __init__(self, name: str = "hvg", threads: int = 0, validate_input: bool = True,
                 corridor: int = -1):
        self._post = _hvg._PostProcessor(name, threads, validate_input, corridor)

    @property
    def name(self) -> str:
        return self._post.name

    def run(self, grid: Grid, path) -> PostResult:
        """The post-processed path; hvg.Error if path is empty or not valid on grid (or, for
        stringpull, not a grid path), hvg.ArrayError if it is not an (N, 2) array of finite
        numbers."""
        return PostResult._from(self._post.run(grid, path))


def search(grid: Grid, start: Sequence[int], goal: Sequence[int], planner: str = "jps",
           weight: float = 3.0) -> SearchResult:
    """One search (reuse a Search for many)."""
    return Search(grid, planner, weight).search(start, goal)


def postprocess(grid: Grid, path, post: str = "hvg", threads: int = 0) -> PostResult:
    """One post-processing run by name (reuse a PostProcessor for many)."""
    return PostProcessor(post, threads).run(grid, path)


def hvg(grid: Grid, path, threads: int = 0) -> PostResult:
    """HVG on one path: no longer than the shortest path homotopic to it."""
    return postprocess(grid, path, "hvg", threads)


def hvgplus(grid: Grid, path, threads: int = 0) -> PostResult:
    """HVG, then an exact any-angle search between the ends; the shorter (may leave the path's
    homotopy class)."""
    return postprocess(grid, path, "hvgplus", threads)


def validate(grid: Grid, path) -> PathCheck:
    """Whether path is a valid path on grid (exact; docs/geometry.md has the rules)."""
    valid, message = _hvg._validate(grid, path)
    return PathCheck(valid, message)


def plan(grid: Grid, start: Sequence[int], goal: Sequence[int], planner: str = "jps",
         post: str = "hvg", weight: float = 3.0, threads: int = 0) -> PlanResult:
    """Search, then post-process: both steps of one query."""
    s = search(grid, start, goal, planner, weight)
    if not s.found:
        empty = np.zeros((0, 2))
        return PlanResult(False, empty, float("nan"), s.path, float("nan"), s.micros, 0.0,
                          search=s)
    p = postprocess(grid, s.path, post, threads)
    return PlanResult(True, p.path, p.length, s.path, s.length, s.micros, p.micros, search=s,
                      post=p)


@dataclasses.dataclass
class PlanBatch:
    """plan_many's results, in query order, as whole-batch arrays (compact to pickle).

    batch[i] is query i's PlanResult; found, length, grid_length, ... are arrays over the
    queries; paths[i] is query i's final path (empty when not found or failed); errors[i] is ""
    unless query i failed (ok[i] False)."""

    ok: np.ndarray
    found: np.ndarray
    length: np.ndarray
    grid_length: np.ndarray
    search_micros: np.ndarray
    post_micros: np.ndarray
    expanded: np.ndarray
    returned_input: np.ndarray
    errors: List[str]
    path_offsets: np.ndarray
    path_points: np.ndarray
    grid_path_offsets: Optional[np.ndarray] = None
    grid_path_points: Optional[np.ndarray] = None

    def __len__(self) -> int:
        return len(self.ok)

    def _path(self, points, offsets, i):
        return points[offsets[i]:offsets[i + 1]]

    @property
    def paths(self) -> List[np.ndarray]:
        return [self._path(self.path_points, self.path_offsets, i) for i in range(len(self))]

    @property
    def grid_paths(self) -> Optional[List[np.ndarray]]:
        if self.grid_path_points is None:
            return None
        return [self._path(self.grid_path_points, self.grid_path_offsets, i) for i in range(len(self))]

    def __getitem__(self, i: int) -> PlanResult:
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"query {i} of a batch of {len(self)}")
        grid_path = None
        if self.grid_path_points is not None:
            grid_path = self._path(self.grid_path_points, self.grid_path_offsets, i)
        return PlanResult(bool(self.found[i]), self._path(self.path_points, self.path_offsets, i),
                          float(self.length[i]), grid_path, float(self.grid_length[i]),
                          float(self.search_micros[i]), float(self.post_micros[i]),
                          self.errors[i])

    @staticmethod
    def concat(batches: Sequence["PlanBatch"]) -> "PlanBatch":
        """One batch of the given ones, in their order (e.g. the partitions of a scenario)."""
        if not batches:
            raise Error("PlanBatch.concat: no batches")

        def offsets(name):
            parts, base = [np.zeros(1, dtype=np.int64)], 0
            for b in batches:
                o = getattr(b, name)
                parts.append(o[1:] + base)
                base += int(o[-1])
            return np.concatenate(parts)

        def cat(name):
            return np.concatenate([getattr(b, name) for b in batches])

        with_grid = all(b.grid_path_points is not None for b in batches)
        return PlanBatch(
            cat("ok"), cat("found"), cat("length"), cat("grid_length"), cat("search_micros"),
            cat("post_micros"), cat("expanded"), cat("returned_input"),
            [e for b in batches for e in b.errors], offsets("path_offsets"),
            np.concatenate([b.path_points for b in batches]),
            offsets("grid_path_offsets") if with_grid else None,
            np.concatenate([b.grid_path_points for b in batches]) if with_grid else None)


def plan_many(grid: Grid, starts, goals, planner: str = "jps", post: str = "hvg",
              weight: float = 3.0, jobs: int = 0, threads: int = 1,
              grid_paths: bool = False) -> PlanBatch:
    """Plans query i from starts[i] to goals[i] ((N, 2) lattice points) on `jobs` worker threads
    (0 = one per core), each with its own search and post-processor, with the GIL released.
    Results are in query order and do not depend on jobs; a failing query is reported in the
    batch (ok, errors), not raised. threads: each worker's HVG threads. grid_paths: keep the
    searches' paths too. hvg.Error before planning for a bad name or pairing; Ctrl-C stops it."""
    d = _hvg._plan_many(grid, starts, goals, planner, post, weight, jobs, threads, grid_paths)
    return PlanBatch(**d)


def split(starts, goals, parts: int):
    """(starts, goals) cut into `parts` consecutive pieces of nearly equal size: the partitions
    of a batch to plan on several machines (docs/python.md, "Past one machine")."""
    starts, goals = np.asarray(starts), np.asarray(goals)
    if len(starts) != len(goals):
        raise ArrayError(f"split: {len(starts)} starts but {len(goals)} goals")
    if parts < 1:
        raise Error(f"split: parts must be at least 1, got {parts}")
    bounds = np.linspace(0, len(starts), parts + 1).astype(int)
    return [(starts[a:b], goals[a:b]) for a, b in zip(bounds[:-1], bounds[1:])]
