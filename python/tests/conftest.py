"""Fixtures shared by the tests of the installed rhocop Python module.

ctest runs these with PYTHONPATH at a staged install and RHOCOP_DATA_DIR at
the repository's data folder (tests/CMakeLists.txt)."""

import os
import pathlib

import pytest

import rhocop


def data_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("RHOCOP_DATA_DIR",
                                       pathlib.Path(__file__).parents[2] / "data"))


@pytest.fixture(scope="session")
def maps() -> pathlib.Path:
    return data_dir() / "maps"


@pytest.fixture(scope="session")
def problems() -> pathlib.Path:
    return data_dir() / "problems"


@pytest.fixture(scope="session")
def room(maps) -> "rhocop.Workspace":
    return rhocop.load_workspace(maps / "movingai" / "room-32-32-4.map")


@pytest.fixture(scope="session")
def small() -> "rhocop.Workspace":
    """A 10 x 8 room with an inner wall and a door: missions of a second."""
    return rhocop.Workspace.from_rows([
        "..........",
        "..........",
        "....@.....",
        "....@.....",
        "....@.....",
        "..........",
        "....@.....",
        "....@.....",
    ], source="small-room")


def assert_trajectories_are_a_plan(workspace, trajectories):
    """Every state on a free cell, every step a primitive (at most one cell,
    and a turn only in place), no two robots in one cell at a step."""
    grid = workspace.to_numpy()
    steps = len(trajectories[0])
    assert all(len(t) == steps for t in trajectories)
    for k in range(steps):
        cells = [(t[k][0], t[k][1]) for t in trajectories]
        assert len(set(cells)) == len(cells), f"robots share a cell at step {k}"
        for x, y in cells:
            assert grid[y, x] == 0, f"({x}, {y}) is not free"
        if k == 0:
            continue
        for t in trajectories:
            (x0, y0, h0), (x1, y1, h1) = t[k - 1], t[k]
            moved = abs(x1 - x0) + abs(y1 - y0)
            assert moved <= 1, f"a step of {moved} cells at step {k}"
            assert moved == 0 or h0 == h1, "a turtlebot turned while it moved"
