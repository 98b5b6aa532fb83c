"""Workspaces from files and numpy arrays, and back."""

import os
import pathlib

import numpy as np
import pytest

import rhocop


def test_version_is_the_packages():
    major, minor, patch = rhocop.__version__.split(".")
    assert all(part.isdigit() for part in (major, minor, patch))


def test_the_module_imported_is_the_installed_one():
    where = os.environ.get("PYTHONPATH")
    if not where:
        pytest.skip("not run by ctest against a staged install")
    assert pathlib.Path(rhocop.__file__).parent == pathlib.Path(where.split(os.pathsep)[0])


def test_a_movingai_map_loads_with_its_counts(room):
    assert (room.width, room.height) == (32, 32)
    summary = room.summary()
    assert summary["free_cells"] == room.free_cells == 682
    assert summary["free_cells"] + summary["obstacle_cells"] + summary["unknown_cells"] == 32 * 32
    assert room.cell_size is None


def test_to_numpy_is_indexed_y_then_x(small):
    grid = small.to_numpy()
    assert grid.shape == (8, 10)
    assert grid.dtype == np.int8
    assert grid[2, 4] == 1 and grid[4, 2] == 0
    assert int((grid == 0).sum()) == small.free_cells


def test_from_numpy_round_trips_every_state():
    array = np.zeros((5, 7), dtype=np.int64)
    array[1, 2] = 1
    array[3, 5] = -1
    workspace = rhocop.Workspace.from_numpy(array)
    assert (workspace.width, workspace.height) == (7, 5)
    assert np.array_equal(workspace.to_numpy(), array)
    assert workspace.summary()["unknown_cells"] == 1


def test_from_numpy_takes_booleans_as_obstacles():
    array = np.zeros((4, 4), dtype=bool)
    array[0, 3] = True
    assert rhocop.Workspace.from_numpy(array).to_numpy()[0, 3] == 1


@pytest.mark.parametrize("array, message", [
    (np.full((3, 3), 2), r"\[0, 0\] \(y, x\) is 2"),
    (np.array([[0.0, 0.5]]), r"\[0, 1\] \(y, x\) is 0.5"),
    (np.zeros(4), "2 dimensions"),
    (np.zeros((0, 3)), "side"),
    (np.array([["a"]]), "numbers or booleans"),
])
def test_from_numpy_refuses_what_is_not_a_grid(array, message):
    with pytest.raises(rhocop.Error, match=message):
        rhocop.Workspace.from_numpy(array)


def test_a_saved_workspace_reads_back_the_same(tmp_path, small):
    path = tmp_path / "small.map"
    small.save(path)
    again = rhocop.load_workspace(path)
    assert np.array_equal(again.to_numpy(), small.to_numpy())


def test_a_ros_map_is_coarsened_to_a_cell_size(maps):
    yaml = maps / "ros" / "willow" / "willow-2010-02-18-0.10.yaml"
    fine = rhocop.load_workspace(yaml)
    coarse = rhocop.load_workspace(yaml, cell_size=1.0, occupied_fraction=0.25,
                                   unknown_as="obstacle")
    assert fine.cell_size == pytest.approx(0.1)
    assert coarse.width == fine.width // 10
    assert coarse.free_cells > 0


def test_load_errors_are_rhocops(tmp_path, maps):
    with pytest.raises(rhocop.FileError, match="no such file"):
        rhocop.load_workspace(tmp_path / "absent.map")
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 1\nwidth 2\nmap\n.x\n")
    with pytest.raises(rhocop.ParseError, match="bad.map:5"):
        rhocop.load_workspace(bad)
    with pytest.raises(rhocop.Error, match="unknown_as"):
        rhocop.load_workspace(maps / "ros" / "willow" / "willow-2010-02-18-0.10.yaml",
                              cell_size=1.0, unknown_as="grey")
    assert issubclass(rhocop.ParseError, rhocop.Error)


def test_an_occupancy_grid_has_a_frame_and_its_first_row_is_the_bottom():
    data = np.array([0, -1, 100, 19, 20, 66], dtype=np.int8)
    workspace = rhocop.Workspace.from_occupancy_grid(data, 3, 2, 0.5, origin=(1.0, 2.0, 0.0))
    assert workspace.to_numpy().tolist() == [[0, -1, 1], [0, -1, 1]]
    assert workspace.frame == {"width": 3, "height": 2, "resolution": 0.5,
                               "origin": (1.0, 2.0, 0.0)}
    assert workspace.cell_at(1.1, 2.1) == (0, 1)
    assert workspace.cell_at(0.9, 2.1) is None
    assert workspace.cell_center(2, 0) == pytest.approx((2.25, 2.75))
    with pytest.raises(rhocop.Error, match="occupancy value 101"):
        rhocop.Workspace.from_occupancy_grid(np.array([101]), 1, 1, 1.0)
    with pytest.raises(rhocop.Error, match="no world frame"):
        rhocop.Workspace.from_rows(["."]).cell_at(0.0, 0.0)
