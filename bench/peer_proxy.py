#!/usr/bin/env python3
"""A stand-in for the online peer planner of issue 5 on maps it has no
numbers for (docs/benchmarks.md, "A stand-in for the peer"):

    peer_proxy.py mission MAP.map STARTS.txt [--apart]    the stand-in's THL
    peer_proxy.py heldout RHOCOP [--seeds K] [--first-seed S] [--apart]
                                                          rhocop against it, held out
    peer_proxy.py maps RHOCOP MAP.map ... [--robots 8,16] [--seeds K] [--first-seed S] [--apart]
                                                          the same on any maps

The peer assigns goals (GAMRCPP, "Scalable online coverage path planning
for multi-robot systems", IROS 2022). This stand-in follows that published
scheme, not its code: each horizon every robot gets a distinct uncovered
cell that the robots know to be free, by an assignment of least total
turn-aware travel through known free cells. Each drives there on a
shortest path, and the horizon ends when the first robot arrives. Robots
sense their own cell and its four neighbours, and start facing as their
starts say (`x y H` a line, as `rhocop run --starts` reads). Collisions
are ignored, so it is an optimistic peer: on the peer's own eleven starts
it takes 0.79-1.01 of the peer's steps (0.94, geometric mean). With
`--apart` robots keep out of each other's way, one tick at a time, as the
peer's do (a robot may follow another into the cell it leaves): 0.86-1.06
of the peer's steps (0.96). `heldout` runs rhocop's held-out
missions (bench/heldout: five kinds of map at two sizes, 8 and 16 robots,
seeds 1..K, default 2, or S..S+K-1) and the stand-in from the same
starts, two at a time, and prints the ratios by kind; `maps` does the
same on the MovingAI maps it is given, with the team sizes of --robots.
Needs numpy (Debian's python3-numpy, which scripts/install-deps.sh
installs).
"""
import argparse
import collections
import concurrent.futures
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from movingai import read_map

HERE = Path(__file__).resolve().parent
AHEAD = [(0, -1), (1, 0), (0, 1), (-1, 0)]  # N E S W, y down
HEADINGS = "NESW"
FAR = 10 ** 6


def read_starts(path):
    starts = []
    for line in Path(path).read_text().splitlines():
        parts = line.split()
        if len(parts) >= 2:
            heading = HEADINGS.index(parts[2]) if len(parts) > 2 else 2
            starts.append((int(parts[0]), int(parts[1]), heading))
    return starts


def assign(cost):
    """The column given to each row of `cost` (rows <= columns) for the
    least total: the Hungarian method with potentials, one row at a time."""
    rows, cols = cost.shape
    u = np.zeros(rows + 1)
    v = np.zeros(cols + 1)
    row_of = np.zeros(cols + 1, dtype=np.int64)  # 1-based row on each column, 0 none
    way = np.zeros(cols + 1, dtype=np.int64)
    for i in range(1, rows + 1):
        row_of[0] = i
        j0 = 0
        slack = np.full(cols + 1, np.inf)
        done = np.zeros(cols + 1, dtype=bool)
        while True:
            done[j0] = True
            reduced = cost[row_of[j0] - 1] - u[row_of[j0]] - v[1:]
            open_ = ~done[1:]
            lower = open_ & (reduced < slack[1:])
            slack[1:][lower] = reduced[lower]
            way[1:][lower] = j0
            candidates = np.where(open_, slack[1:], np.inf)
            j1 = int(np.argmin(candidates)) + 1
            delta = candidates[j1 - 1]
            visited = np.nonzero(done)[0]
            u[row_of[visited]] += delta
            v[visited] -= delta
            slack[1:][open_] -= delta
            j0 = j1
            if row_of[j0] == 0:
                break
        while j0 != 0:
            j1 = way[j0]
            row_of[j0] = row_of[j1]
            j0 = j1
    column = [-1] * rows
    for j in range(1, cols + 1):
        if row_of[j] > 0:
            column[row_of[j] - 1] = j - 1
    return column


def searches(known, robot):
    """Turn-aware breadth-first search from `robot` over known free cells:
    steps and predecessor of every state reached."""
    height, width = len(known), len(known[0])
    steps = {robot: 0}
    before = {}
    queue = collections.deque([robot])
    while queue:
        state = queue.popleft()
        x, y, h = state
        dx, dy = AHEAD[h]
        for nxt in ((x + dx, y + dy, h), (x, y, (h + 1) % 4), (x, y, (h + 3) % 4)):
            if (0 <= nxt[0] < width and 0 <= nxt[1] < height and known[nxt[1]][nxt[0]] == 1
                    and nxt not in steps):
                steps[nxt] = steps[state] + 1
                before[nxt] = state
                queue.append(nxt)
    return steps, before


def mission(free, starts, apart=False, stats=None):
    """Steps until every free cell reachable from the starts is covered.
    With `apart`, robots keep out of each other's way (ticks_apart), and
    stats["passed through"] counts the horizons where they could not."""
    stats = stats if stats is not None else collections.Counter()
    height, width = len(free), len(free[0])
    known = [[0] * width for _ in range(height)]  # 0 unknown, 1 free, 2 obstacle
    covered = [[False] * width for _ in range(height)]

    def sense(x, y):
        for dx, dy in [(0, 0)] + AHEAD:
            if 0 <= x + dx < width and 0 <= y + dy < height:
                known[y + dy][x + dx] = 1 if free[y + dy][x + dx] else 2

    reachable = {(x, y) for x, y, _ in starts}
    queue = collections.deque(reachable)
    while queue:
        x, y = queue.popleft()
        for dx, dy in AHEAD:
            cell = (x + dx, y + dy)
            if (0 <= cell[0] < width and 0 <= cell[1] < height and free[cell[1]][cell[0]]
                    and cell not in reachable):
                reachable.add(cell)
                queue.append(cell)
    robots = list(starts)
    for x, y, _ in robots:
        covered[y][x] = True
        sense(x, y)
    left = len(reachable) - len({(x, y) for x, y, _ in robots})
    total = 0
    while left > 0:
        found = [searches(known, robot) for robot in robots]
        # Each robot's nearest way to every uncovered cell it can reach.
        ways = []
        for steps, _ in found:
            best = {}
            for (x, y, h), d in steps.items():
                if not covered[y][x] and d < best.get((x, y), (FAR,))[0]:
                    best[(x, y)] = (d, (x, y, h))
            ways.append(best)
        # Some least-total assignment uses only each robot's len(robots)
        # nearest goals: a robot given another could swap to a free nearer one.
        goals = sorted({g for best in ways
                        for g in sorted(best, key=lambda c: (best[c][0], c[1], c[0]))[:len(robots)]},
                       key=lambda c: (c[1], c[0]))
        if not goals:
            raise RuntimeError("no reachable uncovered cell is known: the stand-in stalls")
        cost = np.full((len(robots), len(goals)), FAR, dtype=np.int64)
        for r, best in enumerate(ways):
            for k, goal in enumerate(goals):
                if goal in best:
                    cost[r, k] = best[goal][0]
        if len(goals) >= len(robots):
            column = assign(cost)
        else:
            by_goal = assign(cost.T.copy())
            column = [-1] * len(robots)
            for k, r in enumerate(by_goal):
                column[r] = k
        paths = []
        for r, k in enumerate(column):
            if k < 0 or cost[r, k] >= FAR:
                paths.append(None)
                continue
            state = ways[r][goals[k]][1]
            path = [state]
            while state in found[r][1]:
                state = found[r][1][state]
                path.append(state)
            paths.append(path[::-1])
        moves = ticks_apart(robots, paths) if apart else None
        if moves is None:
            length = max(1, min(len(p) - 1 for p in paths if p))
            moves = [[p[min(t, len(p) - 1)] if p else robots[r] for r, p in enumerate(paths)]
                     for t in range(1, length + 1)]
            if apart:
                stats["passed through"] += 1
        for states in moves:
            for r, state in enumerate(states):
                x, y, _ = robots[r] = state
                if not covered[y][x]:
                    covered[y][x] = True
                    left -= 1
                sense(x, y)
        total += len(moves)
    return total


def ticks_apart(robots, paths):
    """The robots' states tick by tick along their paths until the first
    arrives, no two in one cell at the end of a tick and no two swapping
    cells; a robot may follow another into the cell it leaves, as the
    peer's robots do. A robot whose way is taken waits, the lower number
    going first; a robot turning in place or waiting keeps its cell. None
    when no robot can move: the horizon then passes as if they could."""
    at = [0] * len(robots)
    states = list(robots)
    moves = []
    while True:
        want = [p[at[r] + 1] if p and at[r] + 1 < len(p) else states[r]
                for r, p in enumerate(paths)]
        go = [want[r][:2] != states[r][:2] for r in range(len(robots))]
        changed = True
        while changed:
            changed = False
            holders = collections.defaultdict(list)
            for r in range(len(robots)):
                holders[want[r][:2] if go[r] else states[r][:2]].append(r)
            for rs in holders.values():
                stays = [r for r in rs if not go[r]]
                first = None if stays else min(rs)
                for r in rs:
                    if go[r] and r != first:
                        go[r], changed = False, True
            for r in range(len(robots)):
                for q in range(r + 1, len(robots)):
                    if (go[r] and go[q] and want[r][:2] == states[q][:2]
                            and want[q][:2] == states[r][:2]):
                        go[q], changed = False, True
        turning = [want[r] != states[r] and not go[r] and want[r][:2] == states[r][:2]
                   for r in range(len(robots))]
        if not any(go) and not any(turning):
            return moves or None
        for r in range(len(robots)):
            if go[r] or turning[r]:
                states[r] = want[r]
                at[r] += 1
        moves.append(list(states))
        if any(p and at[r] == len(p) - 1 for r, p in enumerate(paths)):
            return moves


def against_stand_in(rhocop, missions, apart, scratch, kind_of):
    """Runs each mission (map, robots, seed) with rhocop and the stand-in from
    rhocop's starts, two at a time, and prints the ratios, grouped by
    kind_of(map)."""
    def one(m):
        path, robots, seed = m
        record = scratch / f"{path.stem}-R{robots}-s{seed}.json"
        subprocess.run([rhocop, "run", "--map", str(path), "--robots", str(robots),
                        "--seed", str(seed), "--threads", "1", "--quiet",
                        "--out", str(record)], check=True, stdout=subprocess.DEVNULL)
        run = json.loads(record.read_text())
        starts = [(r["start"][0], r["start"][1], HEADINGS.index(r["start"][2]))
                  for r in run["robots"]]
        ours = run["metrics"]["total_horizon_length"]
        proxy = mission(read_map(path), starts, apart)
        return f"{path.stem}-R{robots}-s{seed}", kind_of(path), ours, proxy

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        results = list(pool.map(one, missions))
    kinds = collections.defaultdict(list)
    for name, kind, ours, proxy in results:
        print(f"{name:30s} rhocop {ours:5d}  stand-in {proxy:5d}  {ours / proxy:.3f}")
        kinds[kind].append(ours / proxy)

    def gm(values):
        return math.exp(sum(map(math.log, values)) / len(values))

    for kind, ratios in kinds.items():
        print(f"{kind:22s} gm {gm(ratios):.3f}, highest {max(ratios):.3f}")
    every = [r for ratios in kinds.values() for r in ratios]
    print(f"all                    gm {gm(every):.3f}, highest {max(every):.3f}"
          f" over {len(every)} missions")


def heldout(rhocop, seeds, apart=False, first_seed=1):
    sys.path.insert(0, str(HERE / "heldout"))
    import compare  # noqa: E402  (bench/heldout/compare.py)
    with tempfile.TemporaryDirectory(prefix="rhocop-proxy-") as tmp:
        scratch = Path(tmp)
        subprocess.run([sys.executable, str(HERE / "heldout" / "make_maps.py"), str(scratch)],
                       check=True, stdout=subprocess.DEVNULL)
        missions = compare.held_out_missions(scratch, seeds, first_seed)
        against_stand_in(rhocop, missions, apart, scratch, lambda path: path.stem.split("-")[0])


def on_maps(rhocop, maps, teams, seeds, apart=False, first_seed=1):
    for path in maps:
        if not Path(path).is_file():
            sys.exit(f"peer_proxy: {path}: no such map file")
    missions = [(Path(m), robots, seed) for m in maps for robots in teams
                for seed in range(first_seed, first_seed + seeds)]
    with tempfile.TemporaryDirectory(prefix="rhocop-proxy-") as tmp:
        against_stand_in(rhocop, missions, apart, Path(tmp), lambda path: path.stem)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    one = sub.add_parser("mission")
    one.add_argument("map")
    one.add_argument("starts")
    one.add_argument("--apart", action="store_true", help="robots keep out of each other's way")
    held = sub.add_parser("heldout")
    held.add_argument("rhocop")
    held.add_argument("--seeds", type=int, default=2, help="how many seeds")
    held.add_argument("--first-seed", type=int, default=1, help="the first of them")
    held.add_argument("--apart", action="store_true", help="robots keep out of each other's way")
    on = sub.add_parser("maps")
    on.add_argument("rhocop")
    on.add_argument("maps", nargs="+", help="MovingAI maps")
    on.add_argument("--robots", default="8,16", help="team sizes, comma-separated")
    on.add_argument("--seeds", type=int, default=2, help="how many seeds")
    on.add_argument("--first-seed", type=int, default=1, help="the first of them")
    on.add_argument("--apart", action="store_true", help="robots keep out of each other's way")
    args = parser.parse_args()
    if args.command == "mission":
        stats = collections.Counter()
        print(mission(read_map(args.map), read_starts(args.starts), args.apart, stats))
        if args.apart:
            print(f"{stats['passed through']} horizons passed through a blocked way")
    elif args.command == "heldout":
        heldout(args.rhocop, args.seeds, args.apart, args.first_seed)
    else:
        teams = [int(t) for t in args.robots.split(",")]
        on_maps(args.rhocop, args.maps, teams, args.seeds, args.apart, args.first_seed)


if __name__ == "__main__":
    main()
