#!/usr/bin/env python3
"""Judges a planner change on the six sets of docs/benchmarks.md ("Judging
a change"), about a minute on two cores:

    judge.py run RHOCOP OUT.json [--config FILE] [--seeds K] [--first-seed S]
    judge.py diff BEFORE.json AFTER.json

`run` measures one build (and optionally one configuration file, passed to
every mission) on
  - the 11 empty rows of issue 11 (16 x 16 to 64 x 64, 4 to 32 robots,
    seeds 1..K, default 5, or S..S+K-1 with --first-seed S): THL against
    the floor (free - robots) / robots;
  - the peer suite (`rhocop bench --suite peer`): THL over the peer's;
  - the teams suite's half-slow asynchronous rows (the same seeds):
    makespan in ticks and the robots' idle share;
  - the 60 held-out missions (bench/heldout, seeds 1-3, or S..S+2): THL;
  - 21 fleets leaving a depot (DEPOT_ROWS, the same seeds as the held-out
    missions: the robots on the free cells nearest a cell drawn from the
    seed, facing south): THL;
and writes them to OUT.json. `diff` prints two such files side by side,
with the held-out missions and the depots as the geometric mean of their
THL ratios (the held-out ones by map kind too), and per set how many
missions took fewer steps (or ticks) after and how many more, with the
sign test's p: a change whose split is no more uneven than chance (p
well above 0.05) has not been shown to do anything.
Missions run two at a time, one solver thread each; every number is a
count of steps or ticks, so the results do not depend on the machine.
"""
import argparse
import csv
import json
import math
import random
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "heldout"))
import compare  # noqa: E402  (bench/heldout/compare.py: missions two at a time)
from movingai import free_cells  # noqa: E402  (bench/movingai.py)
MAPS = HERE.parent / "data" / "maps" / "movingai"
# (side, robots): the empty rows of issue 11, as in Table VIII.
EMPTY_ROWS = [(16, 4), (16, 8), (16, 16), (32, 4), (32, 8), (32, 16), (32, 32),
              (64, 4), (64, 8), (64, 16), (64, 32)]
FLOOR_TARGET = 1.35
HELD_OUT_SEEDS = 3
# (map, robots): fleets leaving a depot, on an empty map and held-out kinds.
DEPOT_ROWS = [("empty-64-64", 16), ("empty-64-64", 32), ("cave-64", 32), ("rooms-64", 32),
              ("orchard-64", 32), ("dense-64", 32), ("spiral-64", 16)]


def empty_map(side, folder):
    """An empty MovingAI map of side x side cells in `folder`."""
    path = folder / f"empty-{side}-{side}.map"
    rows = "\n".join("." * side for _ in range(side))
    path.write_text(f"type octile\nheight {side}\nwidth {side}\nmap\n{rows}\n")
    return path


def run_empty(rhocop, config_file, seeds, scratch):
    maps = {side: empty_map(side, scratch) for side in {s for s, _ in EMPTY_ROWS}}
    missions = [(maps[side], robots, seed) for side, robots in EMPTY_ROWS for seed in seeds]
    results = compare.run_missions(rhocop, config_file or "-", missions, scratch)
    rows = {}
    for (path, robots, _), result in zip(missions, results):
        rows.setdefault(f"{path.stem} R{robots}", []).append(result[1])
    return rows


def bench(rhocop, suite, out, config, extra):
    cmd = [rhocop, "bench", "--suite", suite, "--threads", "1", "--jobs", "2", "--quiet",
           "--maps-dir", str(MAPS), "--out", str(out)] + extra + config
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out / "missions.csv", newline="") as f:
        return list(csv.DictReader(f))


def run_peer(rhocop, config, scratch):
    out = scratch / "peer"
    rows = bench(rhocop, "peer", out, config, [])
    summary = (out / "summary.md").read_text()
    found = re.search(r"geometric mean ([\d.]+) over \d+ row\(s\), highest ([\d.]+)", summary)
    return {"thl": {r["row"]: int(r["total_horizon_length"]) for r in rows},
            "geometric_mean": float(found.group(1)), "highest": float(found.group(2))}


def run_teams(rhocop, config, seeds, scratch):
    rows = bench(rhocop, "teams", scratch / "teams", config,
                 ["--filter", "half-slow-async", "--seeds", str(len(seeds)),
                  "--first-seed", str(seeds[0])])
    out = {}
    for r in rows:
        row = out.setdefault(r["row"], {"makespan_ticks": [], "robot_idle_share": []})
        row["makespan_ticks"].append(int(r["makespan_ticks"]))
        row["robot_idle_share"].append(float(r["robot_idle_share"]))
    return out


def depot_starts(map_path, robots, seed):
    """A fleet in its depot: the `robots` free cells nearest (breadth-first,
    four neighbours) a free cell drawn from `seed`, all facing south, as
    a starts file's text."""
    free = set(free_cells(map_path))
    start = random.Random(seed).choice(sorted(free))
    order, seen = [start], {start}
    for x, y in order:
        if len(order) >= robots:
            break
        for cell in ((x + 1, y), (x, y + 1), (x - 1, y), (x, y - 1)):
            if cell in free and cell not in seen:
                seen.add(cell)
                order.append(cell)
    if len(order) < robots:
        raise SystemExit(f"{map_path}: no {robots} free cells round cell {start}")
    return "".join(f"{x} {y} S\n" for x, y in order[:robots])


def held_out_maps(scratch):
    """The folder of bench/heldout's maps in `scratch`, written once."""
    maps = scratch / "held-out-maps"
    if not maps.is_dir():
        subprocess.run([sys.executable, str(HERE / "heldout" / "make_maps.py"), str(maps)],
                       check=True, stdout=subprocess.DEVNULL)
    return maps


def run_depots(rhocop, config_file, first_seed, scratch):
    maps = held_out_maps(scratch)
    empty_map(64, maps)
    missions = []
    for name, robots in DEPOT_ROWS:
        for seed in range(first_seed, first_seed + HELD_OUT_SEEDS):
            path = maps / f"{name}.map"
            starts = scratch / f"{name}-R{robots}-depot-s{seed}.txt"
            starts.write_text(depot_starts(path, robots, seed))
            missions.append((path, robots, seed, starts))
    return compare.run_missions(rhocop, config_file or "-", missions, scratch)


def run_held_out(rhocop, config_file, first_seed, scratch):
    missions = compare.held_out_missions(held_out_maps(scratch), HELD_OUT_SEEDS, first_seed)
    return compare.run_missions(rhocop, config_file or "-", missions, scratch)


def mean(xs):
    return sum(xs) / len(xs)


def geometric_mean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs))


def floor_of(row):
    side, robots = re.match(r"empty-(\d+)-\d+ R(\d+)", row).groups()
    return (int(side) ** 2 - int(robots)) / int(robots)


def summary_lines(result):
    """Per set: (label, text) lines for one result."""
    lines = []
    empty = result["empty"]
    within = sum(mean(t) / floor_of(row) <= FLOOR_TARGET for row, t in empty.items())
    for row, t in empty.items():
        lines.append((row, f"THL {mean(t):7.1f}  floor x{mean(t) / floor_of(row):.3f}"))
    lines.append(("empty rows", f"gm THL {geometric_mean([mean(t) for t in empty.values()]):.1f}, "
                                f"{within} of {len(empty)} within {FLOOR_TARGET}x the floor"))
    peer = result["peer"]
    lines.append(("peer", f"gm {peer['geometric_mean']:.3f} of the peer's THL, "
                          f"highest {peer['highest']:.3f}"))
    for row, t in result["teams"].items():
        lines.append((row.replace("-rhocop-8-half-slow-async", " async"),
                      f"makespan {mean(t['makespan_ticks']):7.1f}  "
                      f"idle {100 * mean(t['robot_idle_share']):4.1f} %"))
    for label, key in (("held out", "held_out"), ("depots", "depots")):
        missions = result.get(key, [])  # no depots in results from before them
        if missions:
            lines.append((label, f"{len(missions)} missions, "
                                 f"{sum(1 for m in missions if m[2])} complete, gm floor "
                                 f"x{geometric_mean([m[1] / m[4] for m in missions]):.3f}"))
    return lines


def run(args):
    config = ["--config", args.config] if args.config else []
    with tempfile.TemporaryDirectory(prefix="rhocop-judge-") as tmp:
        scratch = Path(tmp)
        seeds = range(args.first_seed, args.first_seed + args.seeds)
        result = {"rhocop": args.rhocop, "config": args.config, "seeds": args.seeds,
                  "first_seed": args.first_seed,
                  "empty": run_empty(args.rhocop, args.config, seeds, scratch),
                  "peer": run_peer(args.rhocop, config, scratch),
                  "teams": run_teams(args.rhocop, config, seeds, scratch),
                  "held_out": run_held_out(args.rhocop, args.config, args.first_seed,
                                           scratch),
                  "depots": run_depots(args.rhocop, args.config, args.first_seed, scratch)}
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    for label, text in summary_lines(result):
        print(f"{label:28s} {text}")


def sign_test(pairs):
    """(fewer, more, same, p) over (before, after) pairs of one set: how
    many missions took fewer steps or ticks (or idled less) after, how
    many more, and the exact two-sided sign test's p for the fewer/more
    split (ties left out), the chance of a split at least as uneven
    between two builds that are no different."""
    fewer = sum(1 for x, y in pairs if y < x)
    more = sum(1 for x, y in pairs if y > x)
    n = fewer + more
    tail = sum(math.comb(n, k) for k in range(min(fewer, more) + 1))
    p = min(1.0, 2 * tail / 2 ** n) if n else 1.0
    return fewer, more, len(pairs) - n, p


def paired_missions(a, b):
    """Per set: its (before, after) pairs, mission by mission."""
    def teams(metric):
        return [xy for row in a["teams"]
                for xy in zip(a["teams"][row][metric], b["teams"][row][metric])]

    return {"empty rows": [xy for row in a["empty"]
                           for xy in zip(a["empty"][row], b["empty"][row])],
            "peer": [(a["peer"]["thl"][row], b["peer"]["thl"][row]) for row in a["peer"]["thl"]],
            "teams (makespan)": teams("makespan_ticks"),
            "teams (idle)": teams("robot_idle_share"),
            "held out": [(x[1], y[1]) for x, y in zip(a["held_out"], b["held_out"])],
            "depots": [(x[1], y[1]) for x, y in zip(a.get("depots", []), b.get("depots", []))]}


def seed_range(result):
    """The empty and teams rows' seeds, as "first-last" (the held-out
    missions' begin at the same first seed)."""
    first = result.get("first_seed", 1)  # results written before --first-seed
    return f"{first}-{first + result['seeds'] - 1}"


def diff(args):
    a = json.loads(Path(args.before).read_text())
    b = json.loads(Path(args.after).read_text())
    for (label, before), (_, after) in zip(summary_lines(a), summary_lines(b)):
        print(f"{label:28s} {before}\n{'':28s} {after}")
    if seed_range(a) != seed_range(b):
        print(f"(no pairing: seeds {seed_range(a)} against {seed_range(b)})")
        return  # the seeded sets' missions are not the same ones
    if [m[0] for m in a["held_out"]] != [m[0] for m in b["held_out"]]:
        # Written by a judge.py that ran the held-out missions of other
        # seeds (before --first-seed moved them too).
        print("(no pairing: the held-out missions are not the same ones)")
        return
    if [m[0] for m in a.get("depots", [])] != [m[0] for m in b.get("depots", [])]:
        print("(no pairing: one result has the depots and the other not)")
        return
    for label, key in (("held out", "held_out"), ("depots", "depots")):
        if b.get(key):
            ratios = [y[1] / x[1] for x, y in zip(a[key], b[key])]
            worst = max(range(len(ratios)), key=lambda k: ratios[k])
            print(f"{label + ', after / before':28s} gm {geometric_mean(ratios):.3f}, "
                  f"highest {ratios[worst]:.3f} ({b[key][worst][0]})")
    ratios = [y[1] / x[1] for x, y in zip(a["held_out"], b["held_out"])]
    # By map kind (a mission's name begins with it: "cave-32-R8-s1").
    kinds = {}
    for mission, ratio in zip(b["held_out"], ratios):
        kinds.setdefault(mission[0].split("-")[0], []).append(ratio)
    print(f"{'held out, by kind':28s} " + ", ".join(
        f"{kind} {geometric_mean(r):.3f}" for kind, r in sorted(kinds.items())))
    for label, pairs in paired_missions(a, b).items():
        if not pairs:
            continue  # results from before the depots
        fewer, more, same, p = sign_test(pairs)
        print(f"{label + ', missions':28s} {fewer} fewer, {more} more, {same} the same "
              f"(sign test p {p:.2f})")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="measure one build (and configuration)")
    r.add_argument("rhocop", help="the rhocop executable")
    r.add_argument("out", help="where the results go (JSON)")
    r.add_argument("--config", help="a configuration file for every mission (docs/cli.md)")
    r.add_argument("--seeds", type=int, default=5,
                   help="how many seeds of the empty and teams rows")
    r.add_argument("--first-seed", type=int, default=1,
                   help="their first seed, and the held-out missions': fresh seeds "
                        "confirm what the usual ones showed")
    d = sub.add_parser("diff", help="two results side by side")
    d.add_argument("before")
    d.add_argument("after")
    args = parser.parse_args()
    if args.command == "run":
        if not 1 <= args.seeds <= 1000 or not 1 <= args.first_seed <= 10 ** 9:
            parser.error("--seeds must be 1 to 1000 and --first-seed 1 to 10^9 "
                         "(rhocop bench's ranges)")
        run(args)
    else:
        diff(args)


if __name__ == "__main__":
    main()
