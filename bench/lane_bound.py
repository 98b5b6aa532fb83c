#!/usr/bin/env python3
"""What a static lane plan takes on the empty rows of issue 11, from the
starts rhocop's missions use (docs/experiments.md, nineteenth session):

    lane_bound.py RHOCOP [--seeds K]

The map known and empty, collisions ignored: the columns are cut into as
many lanes of equal width as there are robots, the robots are matched to
the lanes to finish soonest (a bottleneck assignment), and each drives,
turn-aware, to a corner of its lane and sweeps it column by column
(boustrophedon: a forward move per cell, two rotations between columns).
The cells it covers on its way there are not counted. Such a plan is one
that a planner knowing the map could follow, so it shows how far below
rhocop's THL the empty rows could go; it is no lower bound (the dense
rows have better plans than lanes). Each mission runs once, for its starts.
"""
import argparse
import collections
import json
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from judge import EMPTY_ROWS, FLOOR_TARGET, empty_map  # noqa: E402

HEADINGS = "NESW"
AHEAD = {"N": (0, -1), "E": (1, 0), "S": (0, 1), "W": (-1, 0)}


def steps_from(side, start):
    """Turn-aware steps from `start` (x, y, heading) to every state of an
    empty side x side map: forward, or a quarter turn either way."""
    steps = {start: 0}
    queue = collections.deque([start])
    while queue:
        x, y, h = state = queue.popleft()
        dx, dy = AHEAD[h]
        turn = HEADINGS.index(h)
        for nxt in ((x + dx, y + dy, h), (x, y, HEADINGS[(turn + 1) % 4]),
                    (x, y, HEADINGS[(turn + 3) % 4])):
            if 0 <= nxt[0] < side and 0 <= nxt[1] < side and nxt not in steps:
                steps[nxt] = steps[state] + 1
                queue.append(nxt)
    return steps


def lane_steps(side, width, lane, steps):
    """Steps to sweep lane `lane` (columns lane * width onward), entering
    at whichever of its four corners the robot reaches first."""
    x0, x1 = lane * width, lane * width + width - 1
    corners = [(x0, 0, "S"), (x1, 0, "S"), (x0, side - 1, "N"), (x1, side - 1, "N")]
    sweep = width * side - 1 + 2 * (width - 1)
    return min(steps[c] for c in corners) + sweep


def bottleneck(cost):
    """The smallest makespan of a perfect matching of robots (rows) to
    lanes (columns): binary search on the threshold, augmenting paths."""
    n = len(cost)
    values = sorted({c for row in cost for c in row})

    def matches(limit):
        lane_of = [-1] * n

        def augment(robot, seen):
            for lane in range(n):
                if cost[robot][lane] <= limit and not seen[lane]:
                    seen[lane] = True
                    if lane_of[lane] < 0 or augment(lane_of[lane], seen):
                        lane_of[lane] = robot
                        return True
            return False

        return all(augment(r, [False] * n) for r in range(n))

    lo, hi = 0, len(values) - 1
    while lo < hi:
        mid = (lo + hi) // 2
        if matches(values[mid]):
            hi = mid
        else:
            lo = mid + 1
    return values[lo]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rhocop")
    parser.add_argument("--seeds", type=int, default=5)
    args = parser.parse_args()
    print("| map | robots | floor | rhocop THL | lane plan | lane plan / floor |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        for side, robots in EMPTY_ROWS:
            if side % robots != 0:
                continue
            path = empty_map(side, folder)
            record = folder / "run.json"
            ours, lanes = [], []
            for seed in range(1, args.seeds + 1):
                subprocess.run([args.rhocop, "run", "--map", str(path), "--robots", str(robots),
                                "--seed", str(seed), "--out", str(record), "--quiet"],
                               check=True, capture_output=True)
                run = json.loads(record.read_text())
                ours.append(run["metrics"]["total_horizon_length"])
                starts = [tuple(r["start"]) for r in run["robots"]]
                cost = [[lane_steps(side, side // robots, lane, steps_from(side, s))
                         for lane in range(robots)] for s in starts]
                lanes.append(bottleneck(cost))
            floor = (side * side - robots) / robots
            mean_ours, mean_lanes = sum(ours) / len(ours), sum(lanes) / len(lanes)
            mark = " (within)" if mean_lanes / floor <= FLOOR_TARGET else ""
            print(f"| empty-{side}-{side} | {robots} | {floor:g} | {mean_ours:.1f} | "
                  f"{mean_lanes:.1f} | {mean_lanes / floor:.3f}{mark} |")


if __name__ == "__main__":
    main()
