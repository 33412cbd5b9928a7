"""Searches, post-processors, validate, plan and plan_many: results, statistics, every error,
the path arrays' dtypes and layouts, the GIL, and the same lengths as the command line."""
import csv
import os
import pathlib
import pickle
import subprocess
import threading

import numpy as np
import pytest

import hvg

from conftest import random_free_points, random_grid, read_scenario

START, GOAL = (41, 156), (252, 233)  # across the bundled Berlin map


@pytest.fixture(scope="module")
def random_map():
    return hvg.Grid(random_grid(60, 50, 0.3, 11))


def test_names():
    assert hvg.search_names() == ["astar", "wastar", "jps", "theta", "lazytheta", "anya"]
    assert hvg.post_processor_names() == ["none", "hvg", "hvgplus", "greedy", "stringpull"]
    assert hvg.is_any_angle_search("anya") and not hvg.is_any_angle_search("jps")


@pytest.mark.parametrize("planner", hvg.search_names())
def test_every_search_finds_a_valid_path_with_the_given_ends(berlin, planner):
    r = hvg.search(berlin, START, GOAL, planner)
    assert r.found and r.path.dtype == np.float64 and r.path.shape[1] == 2
    np.testing.assert_array_equal(r.path[0], START)
    np.testing.assert_array_equal(r.path[-1], GOAL)
    assert hvg.validate(berlin, r.path)
    assert r.length == pytest.approx(np.sum(np.hypot(*np.diff(r.path, axis=0).T)))
    assert r.expanded > 0 and r.micros > 0


def test_search_objects_are_reusable_and_weight_counts(berlin):
    s = hvg.Search(berlin, "astar")
    assert s.name == "astar" and s.grid == berlin
    a, b = s.search(START, GOAL), s.search(GOAL, START)
    assert a.length == pytest.approx(b.length)
    w = hvg.search(berlin, START, GOAL, "wastar", weight=5.0)
    assert w.found and w.length >= a.length - 1e-9 and w.expanded < a.expanded


def test_no_path_is_a_result():
    g = hvg.Grid.from_rows(["..@..", "..@..", "..@.."])
    r = hvg.search(g, (0, 0), (5, 0))
    assert not r.found and len(r.path) == 0 and np.isnan(r.length)
    p = hvg.plan(g, (0, 0), (5, 0))
    assert not p.found and p.path.shape == (0, 2)


@pytest.mark.parametrize("start,error,match", [
    ((300, 0), hvg.Error, "outside"),
    ((1.5, 2), hvg.ArrayError, "lattice point"),
    ((1, 2, 3), hvg.ArrayError, "shape"),
    ("ab", hvg.ArrayError, "numbers"),
])
def test_bad_query_points(berlin, start, error, match):
    with pytest.raises(error, match=match):
        hvg.search(berlin, start, GOAL)


def test_bad_planner_names_list_the_valid_ones(berlin):
    with pytest.raises(hvg.Error, match="valid searches: astar, wastar, jps"):
        hvg.search(berlin, START, GOAL, "dijkstra")
    with pytest.raises(hvg.Error, match="valid post-processors: none, hvg"):
        hvg.PostProcessor("taut")
    with pytest.raises(hvg.Error, match="weight"):
        hvg.search(berlin, START, GOAL, "wastar", weight=0.5)


@pytest.mark.parametrize("post", hvg.post_processor_names())
def test_every_post_processor_keeps_the_contract(random_map, post):
    p = hvg.PostProcessor(post)
    assert p.name == post
    starts = random_free_points(random_map, 30, 1)
    goals = random_free_points(random_map, 30, 2)
    runs = 0
    for s, g in zip(starts, goals):
        grid_path = hvg.search(random_map, s, g, "astar")
        if not grid_path.found:
            continue
        runs += 1
        r = p.run(random_map, grid_path.path)
        assert hvg.validate(random_map, r.path), (post, s, g)
        np.testing.assert_array_equal(r.path[0], grid_path.path[0])
        np.testing.assert_array_equal(r.path[-1], grid_path.path[-1])
        assert r.length <= grid_path.length + 1e-9
        assert r.input_length == pytest.approx(grid_path.length)
        assert (r.hvg is not None) == (post in ("hvg", "hvgplus"))
        assert (r.plus is not None) == (post == "hvgplus")
    assert runs > 15


def test_hvg_statistics_and_hvgplus(berlin):
    grid_path = hvg.search(berlin, START, GOAL, "astar").path
    r = hvg.hvg(berlin, grid_path)
    assert isinstance(r.hvg, hvg.HvgStats)
    assert r.hvg.graph_vertices > 2 and r.hvg.edges_kept <= r.hvg.edges_tested
    assert r.hvg.input_points == len(grid_path) and not r.hvg.returned_input
    assert not r.hvg.stopped and r.hvg.table_micros >= 0.0 and r.hvg.edges_hidden >= 0
    plus = hvg.hvgplus(berlin, grid_path)
    assert plus.length <= r.length + 1e-9 and isinstance(plus.plus, hvg.HvgPlusStats)
    assert plus.plus.hvg_length == pytest.approx(r.length)
    assert hvg.postprocess(berlin, grid_path, "greedy").hvg is None


def test_path_dtypes_and_layouts_give_the_same_result(berlin):
    grid_path = hvg.search(berlin, START, GOAL, "astar").path
    expected = hvg.hvg(berlin, grid_path).path
    wide = np.zeros((len(grid_path), 4))
    wide[:, 0], wide[:, 2] = grid_path[:, 0], grid_path[:, 1]
    variants = [grid_path.astype(np.int32), grid_path.astype(np.float32), grid_path.T.copy().T,
                np.asfortranarray(grid_path), wide[:, ::2], grid_path.tolist(),
                grid_path[::-1][::-1]]
    for v in variants:
        np.testing.assert_array_equal(hvg.hvg(berlin, v).path, expected)


@pytest.mark.parametrize("path,error,match", [
    (np.zeros((0, 2)), hvg.Error, "empty"),
    ([[0, 0], [np.nan, 1]], hvg.ArrayError, "not finite"),
    ([[0, 0], [np.inf, 1]], hvg.ArrayError, "not finite"),
    (np.zeros((3, 3)), hvg.ArrayError, r"\(N, 2\)"),
    (np.zeros(4), hvg.ArrayError, r"\(N, 2\)"),
    ([[41, 156], [999, 156]], hvg.Error, "999"),
    ([[41, 156], [252, 233]], hvg.Error, "segment 0"),  # through buildings
])
@pytest.mark.parametrize("post", ["hvg", "hvgplus", "greedy", "none"])
def test_bad_paths_are_errors(berlin, path, error, match, post):
    with pytest.raises(error, match=match):
        hvg.postprocess(berlin, path, post)


def test_stringpull_refuses_any_angle_paths(berlin):
    theta = hvg.search(berlin, START, GOAL, "theta").path
    with pytest.raises(hvg.Error, match="grid path"):
        hvg.postprocess(berlin, theta, "stringpull")


def test_validate(berlin):
    good = hvg.validate(berlin, [[41, 156], [42, 156]])
    assert good and good.valid and good.message == ""
    bad = hvg.validate(berlin, [[41, 156], [252, 233]])
    assert not bad and "segment 0" in bad.message


def test_plan_is_search_then_post(berlin):
    p = hvg.plan(berlin, START, GOAL, "jps", "hvg")
    s = hvg.search(berlin, START, GOAL, "jps")
    assert p.found and p.grid_length == s.length
    np.testing.assert_array_equal(p.path, hvg.hvg(berlin, s.path).path)
    assert p.length == p.post.length and p.post.hvg is not None and p.search.expanded == s.expanded


def test_plan_many_equals_plan_and_does_not_depend_on_jobs(random_map):
    starts = random_free_points(random_map, 80, 3)
    goals = random_free_points(random_map, 80, 4)
    one = hvg.plan_many(random_map, starts, goals, "astar", "hvg", jobs=1, grid_paths=True)
    for jobs in (2, 3, 0):
        many = hvg.plan_many(random_map, starts, goals, "astar", "hvg", jobs=jobs, grid_paths=True)
        np.testing.assert_array_equal(many.found, one.found)
        np.testing.assert_array_equal(many.length, one.length)
        np.testing.assert_array_equal(many.path_points, one.path_points)
        np.testing.assert_array_equal(many.grid_path_points, one.grid_path_points)
    assert len(one) == 80 and one.found.sum() > 40
    for i in range(len(one)):
        p = hvg.plan(random_map, starts[i], goals[i], "astar", "hvg")
        r = one[i]
        assert r.found == p.found and r.error == ""
        if p.found:
            np.testing.assert_array_equal(r.path, p.path)
            np.testing.assert_array_equal(r.grid_path, p.grid_path)
            assert r.length == p.length and r.grid_length == p.grid_length
    assert one[-1].length == one.length[-1] or np.isnan(one.length[-1])
    with pytest.raises(IndexError):
        one[80]


def test_plan_many_reports_failing_queries_and_runs_the_rest(berlin):
    starts = np.array([START, (300, 0), START])
    goals = np.array([GOAL, GOAL, (42, 157)])
    b = hvg.plan_many(berlin, starts, goals, jobs=2)
    assert list(b.ok) == [True, False, True]
    assert "300" in b.errors[1] and b.errors[0] == "" and not b.found[1]
    assert len(b.paths[1]) == 0 and b.found[0] and b.found[2]


def test_plan_many_argument_errors(berlin):
    with pytest.raises(hvg.ArrayError, match="2 starts but 1 goals"):
        hvg.plan_many(berlin, [START, START], [GOAL])
    with pytest.raises(hvg.ArrayError, match="starts 1"):
        hvg.plan_many(berlin, [START, (1.5, 2)], [GOAL, GOAL])
    with pytest.raises(hvg.Error, match="grid paths"):
        hvg.plan_many(berlin, [START], [GOAL], "theta", "stringpull")
    with pytest.raises(hvg.Error, match="unknown search"):
        hvg.plan_many(berlin, [START], [GOAL], "bfs")
    empty = hvg.plan_many(berlin, np.zeros((0, 2)), np.zeros((0, 2)))
    assert len(empty) == 0 and empty.paths == []


def test_plan_many_releases_the_gil(berlin):
    # While a long batch runs in another thread, this thread keeps running Python.
    starts = np.tile(np.array([START]), (60, 1))
    goals = np.tile(np.array([GOAL]), (60, 1))
    started = threading.Event()

    def work():
        started.set()
        hvg.plan_many(berlin, starts, goals, "astar", "hvg", jobs=1)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    spins = 0
    while t.is_alive():
        spins += 1
    t.join()
    assert spins > 10000


def test_objects_are_safe_from_several_python_threads(berlin):
    s = hvg.Search(berlin, "jps")
    p = hvg.PostProcessor("hvgplus")
    expected = p.run(berlin, s.search(START, GOAL).path).length
    lengths = []

    def work():
        for _ in range(5):
            lengths.append(p.run(berlin, s.search(START, GOAL).path).length)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert lengths == [expected] * 20


def test_results_pickle_compactly(berlin):
    starts = random_free_points(berlin, 200, 5)
    goals = random_free_points(berlin, 200, 6)
    b = hvg.plan_many(berlin, starts, goals)
    data = pickle.dumps(b)
    assert len(data) < 16 * len(b.path_points) + 100 * len(b) + 2000
    back = pickle.loads(data)
    np.testing.assert_array_equal(back.path_points, b.path_points)
    assert back.errors == b.errors and back[7].length == b[7].length or np.isnan(b.length[7])
    r = pickle.loads(pickle.dumps(hvg.plan(berlin, START, GOAL)))
    assert r.post.hvg.graph_vertices > 0


def test_concat_and_split_give_the_whole_batch(berlin):
    starts = random_free_points(berlin, 50, 7)
    goals = random_free_points(berlin, 50, 8)
    whole = hvg.plan_many(berlin, starts, goals, grid_paths=True)
    parts = hvg.split(starts, goals, 3)
    assert [len(s) for s, _ in parts] == [16, 17, 17]
    joined = hvg.PlanBatch.concat([hvg.plan_many(berlin, s, g, grid_paths=True) for s, g in parts])
    np.testing.assert_array_equal(joined.path_offsets, whole.path_offsets)
    np.testing.assert_array_equal(joined.path_points, whole.path_points)
    np.testing.assert_array_equal(joined.grid_path_offsets, whole.grid_path_offsets)
    np.testing.assert_array_equal(joined.length, whole.length)
    with pytest.raises(hvg.Error):
        hvg.split(starts, goals, 0)
    with pytest.raises(hvg.Error):
        hvg.PlanBatch.concat([])


def test_the_same_lengths_as_the_command_line(shared_maps, tmp_path):
    cli = pathlib.Path(os.environ.get("HVG_BIN_DIR", "")) / "hvg"
    if not cli.exists():
        pytest.skip(f"no {cli}")
    m = shared_maps / "street" / "512" / "Berlin_0_512.map"
    out = tmp_path / "out.csv"
    subprocess.run([str(cli), "scen", "--map", str(m), "--scen", f"{m}.scen", "--limit", "400",
                    "--planner", "jps", "--post", "hvg", "--csv", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    starts, goals, octile = read_scenario(f"{m}.scen", 400)
    b = hvg.plan_many(hvg.Grid.from_file(str(m)), starts, goals, "jps", "hvg")
    assert len(rows) == len(b) == 400
    for i, row in enumerate(rows):
        # The CSV writes the shortest text that reads back as the same double: exact equality.
        assert float(row["final_length"]) == b.length[i], i
        assert float(row["grid_length"]) == b.grid_length[i], i
        assert int(row["vertices"]) == len(b.paths[i]), i


def test_ctrl_c_stops_a_batch(berlin):
    import signal
    import time

    starts = np.tile(np.array([START]), (20000, 1))
    goals = np.tile(np.array([GOAL]), (20000, 1))
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        hvg.plan_many(berlin, starts, goals, "astar", "hvg", jobs=2)
    timer.join()
    # 20,000 A* queries across the map take minutes; the batch stops soon after the signal.
    assert time.monotonic() - t0 < 20
