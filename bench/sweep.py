#!/usr/bin/env python3
"""Random missions off the benchmark sets, each checked for completion and
for a valid record (docs/hardening.md, "A second referee for team records"):

    sweep.py RHOCOP {options,short-sensors,teams,preset,knobs} [--seed S]
             [--missions N] [--jobs J] [--keep DIR] [--maps-dir DIR]

- `options`: 1-16 identical robots on ten of the repository's maps, with
  random motion model, guidance, sensor range and field of view, L_min,
  rho, dropping, obstacle sighting and the paper preset;
- `short-sensors`: the same robots with range-1 or range-2 sensors of 45 to
  120 degrees under the paper's fields or frontier paths, a fifth of them
  with the paper preset;
- `teams`: teams of one or two short-sensor types (turtlebots and grid
  robots, forward moves of 1 or 2 ticks) on either schedule, with any of
  the three guidance policies, a fifth of them with the paper preset;
- `preset`: the paper preset with any sensor, L_min and rho, and with
  the paper's fields, frontier paths or shares, on the repository's maps
  and on the ROS willow map at 0.4-0.8 m cells;
- `knobs`: the other settings of `rhocop run`: the ideal, solo and total
  modes, a fixed horizon, the weights and costs of Eq. 9-10, kappa,
  rho for the active robots, breakdowns of some robots, the Z3 planner
  on the small maps, and a planner latency.

`--maps-dir DIR` draws the maps from the MovingAI maps in DIR of at most
25 000 free cells instead of the repository's (maps it does not carry:
the MovingAI benchmark's other workspaces). Each mission's options come
from its index, --seed and the maps alone, so a line of
the report is a command to run again. A mission that ends incomplete (exit
3), fails, or writes a record `rhocop validate` refuses is reported with
its command line; the exit status is 1 if any was. Missions run --jobs at a
time, one solver thread each.
"""
import argparse
import os
import random
import shlex
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import movingai

MAPS = Path(__file__).resolve().parent.parent / "data" / "maps" / "movingai"
OPTION_MAPS = ["empty-8-8", "empty-16-16", "empty-32-32", "room-32-32-4", "maze-32-32-4",
               "random-32-32-10", "warehouse-10-20-10-2-1", "den312d", "random-64-64-10",
               "room-64-64-8"]
SHORT_SENSOR_MAPS = ["empty-16-16", "empty-32-32", "room-32-32-4", "maze-32-32-4",
                     "random-32-32-10", "warehouse-10-20-10-2-1", "den312d", "random-64-64-10"]
PRESET_MAPS = OPTION_MAPS[1:]
TEAM_MAPS = SHORT_SENSOR_MAPS[:-1]
WILLOW = MAPS.parent / "ros" / "willow" / "willow-2010-02-18-0.10.yaml"
TIMEOUT_S = 900


def free_cells(map_name):
    """The free cells of a MovingAI map, as (x, y)."""
    return movingai.free_cells(MAPS / f"{map_name}.map")


def options_mission(rng):
    """Identical robots with any options."""
    map_name = rng.choice(OPTION_MAPS)
    args = ["--robots", str(rng.randint(1, 6 if map_name == "empty-8-8" else 16))]
    grid = rng.random() < 0.3
    if grid:
        args += ["--motion", "grid"]
    if rng.random() < 0.4:
        args += ["--guidance", rng.choice(["paper", "frontier"])]
    if rng.random() < 0.4:
        args += ["--sensor-range", str(rng.randint(1, 8))]
    if rng.random() < 0.3 and not grid:
        args += ["--fov", str(rng.choice([45, 60, 120, 180, 360]))]
    if rng.random() < 0.3:
        args += ["--lmin", str(rng.randint(1, 4))]
    if rng.random() < 0.3:
        args += ["--rho-cluster", str(rng.randint(1, 5))]
    if rng.random() < 0.2:
        args += ["--no-drop"]
    if rng.random() < 0.2:
        args += ["--sight-obstacles", "face"]
    if rng.random() < 0.15:
        args += ["--preset", "paper"]
    return map_name, args


def short_sensor_mission(rng):
    """Identical turtlebots that see one or two cells, on fields or paths."""
    map_name = rng.choice(SHORT_SENSOR_MAPS)
    args = ["--robots", str(rng.randint(1, 16)),
            "--sensor-range", str(rng.choice([1, 1, 2])),
            "--fov", str(rng.choice([45, 60, 90, 90, 120])),
            "--guidance", rng.choice(["paper", "frontier"])]
    if rng.random() < 0.3:
        args += ["--lmin", str(rng.randint(1, 4))]
    if rng.random() < 0.2:
        args += ["--no-drop"]
    if rng.random() < 0.2:
        args += ["--preset", "paper"]
    return map_name, args


def preset_mission(rng):
    """The paper preset with any sensor and horizon; a map path and its args."""
    args = []
    if rng.random() < 0.3:
        map_path = str(WILLOW)
        args += ["--cell-size", str(rng.choice([0.4, 0.5, 0.6, 0.8]))]
    else:
        map_path = str(MAPS / f"{rng.choice(PRESET_MAPS)}.map")
    grid = rng.random() < 0.2
    args += ["--robots", str(rng.randint(1, 16)), "--preset", "paper",
             "--sensor-range", str(rng.randint(1, 6)),
             "--fov", "360" if grid else str(rng.choice([45, 60, 90, 120, 360]))]
    if grid:
        args += ["--motion", "grid"]
    if rng.random() < 0.5:
        args += ["--lmin", str(rng.randint(2, 4))]
    if rng.random() < 0.3:
        args += ["--rho-cluster", str(rng.randint(1, 5))]
    if rng.random() < 0.5:
        args += ["--guidance", rng.choice(["frontier", "shares"])]
    return map_path, args


def knobs_mission(rng):
    """Identical robots under the settings the other kinds leave at their defaults."""
    map_name = rng.choice(OPTION_MAPS)
    robots = rng.randint(1, 6 if map_name == "empty-8-8" else 12)
    mode = rng.choice(["rhocop", "rhocop", "ideal", "solo", "total"])
    args = ["--mode", mode] + ([] if mode == "solo" else ["--robots", str(robots)])
    if mode == "solo":
        robots = 1
    if rng.random() < 0.3:
        args += ["--motion", "grid"]
    if rng.random() < 0.3:
        args += ["--horizon", str(rng.randint(1, 5))]
    for flag, values in [("--M", [0, 1, 20]), ("--w-unexplored", [0, 0.1, 2]),
                         ("--w-visible", [0, 0.5, 2]), ("--w-covered", [0, 0.1, 2]),
                         ("--kappa", [0, 0.2, 0.9]), ("--rho-active", [0.5, 1, 3]),
                         ("--move-cost", [0, 0.05, 1]), ("--rotate-cost", [0, 0.05, 1]),
                         ("--wait-cost", [0.05, 0.5])]:
        if rng.random() < 0.15:
            args += [flag, str(rng.choice(values))]
    if robots > 1 and rng.random() < 0.2:
        for robot in rng.sample(range(robots), rng.randint(1, robots - 1)):
            args += ["--fail", f"{robot}@{rng.randint(1, 30)}"]
    if len(free_cells(map_name)) <= 256 and rng.random() < 0.3:
        args += ["--planner", "z3"]
    if rng.random() < 0.1:
        args += ["--plan-latency", str(rng.randint(1, 4))]
    if rng.random() < 0.15:
        args += ["--preset", "paper"]
    if rng.random() < 0.3:
        args += ["--guidance", rng.choice(["paper", "frontier"])]
    return map_name, args


def team_mission(rng, team_file):
    """A team of short-sensor types, written to `team_file`."""
    map_name = rng.choice(TEAM_MAPS)
    lines = ["types:"]
    types = rng.randint(1, 2)
    for t in range(types):
        if rng.random() < 0.7:
            lines.append(f"  t{t}: {{motion: turtlebot, durations: {{forward: {rng.randint(1, 2)}, "
                         f"rotate: 1, wait: 1}}, sensor: {{range: {rng.choice([1, 1, 2])}, "
                         f"fov_deg: {rng.choice([45, 60, 90])}}}}}")
        else:
            lines.append(f"  t{t}: {{motion: grid, durations: {{move: {rng.randint(1, 2)}, "
                         "wait: 1}, sensor: {range: 1, fov_deg: 360}}")
    lines.append("robots:")
    for x, y in rng.sample(free_cells(map_name), rng.randint(1, 10)):
        lines.append(f"  - {{x: {x}, y: {y}, heading: {rng.choice('NESW')}, "
                     f"type: t{rng.randrange(types)}}}")
    Path(team_file).write_text("\n".join(lines) + "\n")
    args = ["--team", str(team_file), "--schedule", rng.choice(["sync", "async"]),
            "--guidance", rng.choice(["paper", "frontier", "shares"])]
    if rng.random() < 0.3:
        args += ["--lmin", str(rng.randint(1, 4))]
    if rng.random() < 0.2:
        args += ["--preset", "paper"]
    return map_name, args


def use_maps_of(folder, parser):
    """Every kind draws from the MovingAI maps of `folder` up to 25 000 free cells."""
    global MAPS, OPTION_MAPS, SHORT_SENSOR_MAPS, PRESET_MAPS, TEAM_MAPS
    MAPS = folder
    names = sorted(m.stem for m in folder.glob("*.map") if len(free_cells(m.stem)) <= 25000)
    if not names:
        parser.error(f"{folder}: no MovingAI map of at most 25 000 free cells")
    OPTION_MAPS = SHORT_SENSOR_MAPS = PRESET_MAPS = TEAM_MAPS = names


def run_one(rhocop, kind, seed, index, work):
    """One mission: None if it completed with a valid record, else a report."""
    rng = random.Random(seed * 100000 + index)
    if kind == "preset":
        map_path, args = preset_mission(rng)
    else:
        if kind == "teams":
            map_name, args = team_mission(rng, work / f"team{index}.yaml")
        elif kind == "short-sensors":
            map_name, args = short_sensor_mission(rng)
        elif kind == "knobs":
            map_name, args = knobs_mission(rng)
        else:
            map_name, args = options_mission(rng)
        map_path = str(MAPS / f"{map_name}.map")
    record = work / f"run{index}.json"
    command = [rhocop, "run", "--map", map_path, *args, "--seed", str(rng.randint(1, 999)),
               "--threads", "1", "--quiet", "--out", str(record)]
    shown = shlex.join(command[1:-2])
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"{index}: over {TIMEOUT_S} s: {shown}"
    if done.returncode != 0:
        last = done.stderr.strip().splitlines()[-1:] or [""]
        return f"{index}: exit {done.returncode} ({last[0]}): {shown}"
    coarsened = args[args.index("--cell-size"):][:2] if "--cell-size" in args else []
    checked = subprocess.run([rhocop, "validate", str(record), "--map", map_path, *coarsened],
                             capture_output=True, text=True)
    if checked.returncode != 0:
        return f"{index}: record refused ({checked.stdout.strip()[-200:]}): {shown}"
    record.unlink()
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rhocop")
    parser.add_argument("kind", choices=["options", "short-sensors", "teams", "preset", "knobs"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--missions", type=int, default=200)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--keep", help="keep team files and failed missions' records here")
    parser.add_argument("--maps-dir", help="draw the maps from the MovingAI maps in this folder")
    a = parser.parse_args()
    if a.missions < 1 or a.jobs < 1:
        parser.error("--missions and --jobs must be at least 1")
    if a.maps_dir:
        use_maps_of(Path(a.maps_dir).resolve(), parser)
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(a.keep or scratch)
        os.makedirs(work, exist_ok=True)
        with ThreadPoolExecutor(a.jobs) as pool:
            reports = [r for r in pool.map(
                lambda i: run_one(a.rhocop, a.kind, a.seed, i, work), range(a.missions)) if r]
    for r in reports:
        print(r)
    print(f"{a.kind}, seed {a.seed}: {a.missions - len(reports)} of {a.missions} missions "
          "complete with valid records")
    return 1 if reports else 0


if __name__ == "__main__":
    sys.exit(main())
