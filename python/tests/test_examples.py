"""The example scripts of docs/python.md run as written."""

import os
import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(os.environ.get("RHOCOP_SOURCE_DIR",
                                       pathlib.Path(__file__).parents[2])) / "examples" / "python"


def test_the_team_size_sweep_runs_on_its_own_workspace():
    out = subprocess.run([sys.executable, str(EXAMPLES / "team_size_sweep.py")],
                         capture_output=True, text=True, timeout=300, check=True).stdout
    assert "THL / floor" in out
    assert "the Python planner solved" in out


def test_the_team_size_sweep_runs_on_a_map_file(maps):
    out = subprocess.run([sys.executable, str(EXAMPLES / "team_size_sweep.py"),
                          str(maps / "movingai" / "empty-16-16.map"), "2", "4"],
                         capture_output=True, text=True, timeout=300, check=True).stdout
    lines = [line.split() for line in out.splitlines()]
    ratios = [float(row[2]) for row in lines if len(row) == 3 and row[0] in ("2", "4")]
    assert len(ratios) == 2 and all(1.0 <= r <= 3.0 for r in ratios)
