"""hvg.Grid: from arrays of every accepted dtype and layout, from map files, edits, inflation,
the world frame, pickling."""
import pickle

import numpy as np
import pytest

import hvg

from conftest import random_grid

ROWS = ["..@..", "..@..", "....@"]


def test_from_rows_and_array_agree_and_row_zero_is_y_zero():
    g = hvg.Grid.from_rows(ROWS)
    a = np.array([[c == "@" for c in r] for r in ROWS])
    assert g == hvg.Grid(a)
    assert (g.width, g.height, g.shape) == (5, 3, (3, 5))
    assert g.is_blocked(2, 0) and g.is_blocked(4, 2) and not g.is_blocked(4, 0)
    assert g.is_blocked(-1, 0) and g.is_blocked(5, 0)  # outside the map
    np.testing.assert_array_equal(g.blocked, a)
    assert g.blocked.dtype == np.bool_
    assert g.free_count == 12


@pytest.mark.parametrize("dtype", [np.bool_, np.uint8, np.int8, np.int32, np.uint16, np.int64])
def test_every_integer_dtype_means_nonzero_blocked(dtype):
    a = random_grid(17, 11, 0.3, 1)
    values = a.astype(dtype)
    if np.dtype(dtype) != np.bool_:
        values = values * (np.iinfo(dtype).max if np.dtype(dtype).kind == "u" else 3)
    if np.dtype(dtype).itemsize > 1:
        values[a] = 256  # nonzero, but 0 as a uint8 cast
    np.testing.assert_array_equal(hvg.Grid(values).blocked, a)


def test_transposed_sliced_and_fortran_arrays_read_as_their_values():
    a = random_grid(40, 30, 0.35, 2)
    for view in [a.T, a[::2, 1::3], a[5:20, ::-1], np.asfortranarray(a), a.T.copy().T]:
        assert not view.flags.c_contiguous or view is a
        np.testing.assert_array_equal(hvg.Grid(view).blocked, view)
    assert hvg.Grid(a.T).shape == (40, 30)


def test_a_list_of_lists_is_an_array_too():
    assert hvg.Grid([[0, 1], [0, 0]]).is_blocked(1, 0)


@pytest.mark.parametrize("bad,what", [
    (np.zeros((3, 3), dtype=float), "dtype float64"),
    (np.zeros(5, dtype=bool), "2-D"),
    (np.zeros((2, 2, 2), dtype=bool), "2-D"),
    (np.array([["a", "b"]]), "dtype"),
])
def test_bad_arrays_are_array_errors(bad, what):
    with pytest.raises(hvg.ArrayError, match=what):
        hvg.Grid(bad)


def test_errors_are_value_errors_with_a_hierarchy():
    assert issubclass(hvg.Error, ValueError)
    assert issubclass(hvg.ParseError, hvg.Error) and issubclass(hvg.ArrayError, hvg.Error)


def test_empty_and_huge_grids():
    assert hvg.Grid(np.zeros((0, 0), dtype=bool)).shape == (0, 0)
    with pytest.raises(hvg.Error, match="2\\^20"):
        hvg.Grid(1 << 21, 1)


def test_edits_and_their_errors():
    g = hvg.Grid(6, 4)
    assert g.free_count == 24
    g.set_blocked(1, 2)
    g.set_blocked_rect(3, 0, 4, 1)
    assert g.is_blocked(1, 2) and g.is_blocked(4, 1) and g.free_count == 19
    g.set_blocked(1, 2, False)
    assert not g.is_blocked(1, 2)
    with pytest.raises(hvg.Error, match="outside"):
        g.set_blocked(6, 0)
    with pytest.raises(hvg.Error):
        g.set_blocked_rect(0, 0, 9, 9)
    assert g.free_count == 20  # no change on error


def test_inflated_blocks_cells_near_obstacles_and_the_edge():
    g = hvg.Grid(9, 9)
    g.set_blocked(4, 4)
    inf = g.inflated(1.0)
    assert inf.is_blocked(4, 4) and inf.is_blocked(3, 4) and inf.is_blocked(0, 0)
    assert not inf.is_blocked(2, 2)
    assert g.free_count == 80  # the original is unchanged
    with pytest.raises(hvg.Error):
        g.inflated(float("nan"))


def test_map_files(tmp_path, berlin_file, source_dir):
    g = hvg.Grid.from_file(str(berlin_file))
    assert g.shape == (256, 256) and g.free_count == 48147 and g.frame is None
    # PGM: dark pixels blocked; invert swaps them. Image row 0 is y = 0.
    pgm = tmp_path / "m.pgm"
    pgm.write_bytes(b"P5 3 2 255\n" + bytes([0, 255, 255, 255, 255, 10]))
    img = hvg.Grid.from_file(str(pgm))
    np.testing.assert_array_equal(img.blocked, [[True, False, False], [False, False, True]])
    np.testing.assert_array_equal(hvg.Grid.from_file(str(pgm), invert=True).blocked, ~img.blocked)
    # A ROS map.yaml: its frame; its bottom image row is y = 0.
    yaml = hvg.Grid.from_file(str(source_dir / "data" / "floorplan.yaml"))
    assert yaml.frame is not None and yaml.frame.resolution > 0
    pts = np.array([[0.0, 0.0], [10.0, 4.0]])
    world = yaml.to_world(pts)
    f = yaml.frame
    np.testing.assert_allclose(world, [[f.origin_x, f.origin_y],
                                       [f.origin_x + 10 * f.resolution, f.origin_y + 4 * f.resolution]])
    np.testing.assert_allclose(yaml.from_world(world), pts)
    with pytest.raises(hvg.Error, match="no world frame"):
        g.to_world(pts)


def test_bad_files_are_parse_errors_naming_file_and_line(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth x\nmap\n..\n..\n")
    with pytest.raises(hvg.ParseError) as e:
        hvg.Grid.from_file(str(bad))
    assert e.value.file == str(bad) and e.value.line == 3 and "bad.map:3" in str(e.value)
    with pytest.raises(hvg.ParseError) as e:
        hvg.Grid.from_file(str(tmp_path / "missing.map"))
    assert e.value.line == 0


def test_pickle_is_compact_and_keeps_cells_and_frame(source_dir):
    g = hvg.Grid(random_grid(300, 200, 0.3, 3))
    data = pickle.dumps(g)
    assert len(data) < 300 * 200 / 8 + 200  # the cells as bits, not objects
    back = pickle.loads(data)
    assert back == g and back is not g
    yaml = hvg.Grid.from_file(str(source_dir / "data" / "floorplan.yaml"))
    back = pickle.loads(pickle.dumps(yaml))
    assert back == yaml and back.frame.resolution == yaml.frame.resolution
    assert back.frame.origin_x == yaml.frame.origin_x


def test_repr():
    assert repr(hvg.Grid(3, 2)) == "hvg.Grid(3 x 2, 6 free cells)"
