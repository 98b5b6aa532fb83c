"""How mission length falls with team size: a notebook-style rhocop script.

Run it as  python3 team_size_sweep.py MAP [TEAM SIZES...]  (docs/python.md).
Each cell below is one step a notebook would have.
"""

import sys

import numpy as np

import rhocop

# --- A workspace: from a file, or built from a numpy array -----------------
path = sys.argv[1] if len(sys.argv) > 1 else None
if path:
    workspace = rhocop.load_workspace(path)
else:
    grid = np.zeros((24, 24), dtype=np.int8)
    grid[8, 2:20] = 1       # a wall with a gap at its east end
    grid[16, 4:24] = 1      # and one with a gap at its west end
    workspace = rhocop.Workspace.from_numpy(grid, source="two-walls")
teams = [int(n) for n in sys.argv[2:]] or [2, 4, 8]
print(workspace)

# --- Missions, one per team size, three seeds each -------------------------
rows = []
for robots in teams:
    lengths = []
    for seed in (1, 2, 3):
        record = rhocop.run_mission(workspace, robots=robots, seed=seed)
        assert record.complete and record.validate(workspace) == []
        lengths.append(record.metrics["total_horizon_length"])
    floor = (workspace.free_cells - robots) / robots
    rows.append((robots, float(np.median(lengths)), float(np.median(lengths)) / floor))

print(f"{'robots':>6} {'median THL':>10} {'THL / floor':>11}")
for robots, thl, ratio in rows:
    print(f"{robots:>6} {thl:>10.0f} {ratio:>11.2f}")

# --- Coverage over time of the largest team, as an array -------------------
record = rhocop.run_mission(workspace, robots=teams[-1], seed=1)
coverage = record.coverage / workspace.free_cells
half = int(np.argmax(coverage >= 0.5)) + 1
print(f"{teams[-1]} robots: half the floor after {half} of {record.horizons} horizons")

# --- A planner written in Python, in a mission -----------------------------
class CountingPlanner(rhocop.CoveragePlanner):
    """rhocop's branch and bound underneath, counting its problems."""

    solves = 0

    def solve(self, problem, limits):
        CountingPlanner.solves += 1
        return rhocop.solve(problem, "bnb", budget=limits.resource_limit)


rhocop.register_planner("counting", CountingPlanner)
mine = rhocop.run_mission(workspace, robots=teams[0], seed=1, config={"planner": "counting"})
print(f"the Python planner solved {CountingPlanner.solves} cluster problems "
      f"in {mine.horizons} horizons")
