#!/usr/bin/env python3
"""Runs the held-out missions of docs/benchmarks.md under one configuration
and, given a second result file, compares total horizon lengths.

    compare.py run RHOCOP MAPS_DIR CONFIG.yaml|- OUT.json [--seeds K]
    compare.py diff BEFORE.json AFTER.json

`run` writes [mission, THL, complete, planning s, floor] per mission: each
held-out map with 8 and 16 robots, at random starts, seeds 1..K (default 2),
two missions side by side, one solver thread each. `diff` prints the ratio
per mission and the geometric mean.
"""
import concurrent.futures
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path


def held_out_missions(maps, seeds, first_seed=1):
    """(map, robots, seed): each map in `maps` with 8 and 16 robots, seeds
    first_seed..first_seed + K - 1."""
    return [(m, robots, seed) for m in sorted(Path(maps).glob("*.map"))
            for robots in (8, 16) for seed in range(first_seed, first_seed + seeds)]


def run(rhocop, maps, config, out, seeds):
    missions = held_out_missions(maps, seeds)
    with tempfile.TemporaryDirectory(prefix="rhocop-heldout-") as tmp:
        scratch = Path(tmp)
        results = run_missions(rhocop, config, missions, scratch)
    Path(out).write_text(json.dumps(results))
    for r in results:
        print(*r)


def run_missions(rhocop, config, missions, scratch):
    """[mission, THL, complete, planning s, floor] of each mission (map,
    robots, seed, and optionally a starts file the robots start from
    instead of random cells), two at a time, their records written into
    `scratch`."""
    def one(mission):
        path, robots, seed, *starts = mission  # (map, robots, seed[, starts file])
        record = scratch / f"{path.stem}-R{robots}{'-depot' if starts else ''}-s{seed}.json"
        placed = ["--starts", str(starts[0])] if starts else ["--robots", str(robots)]
        cmd = [rhocop, "run", "--map", str(path), *placed, "--seed", str(seed),
               "--threads", "1", "--quiet", "--out", str(record)]
        if config != "-":
            cmd += ["--config", config]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        m = json.loads(record.read_text())["metrics"]
        floor = (m["reachable_free_cells"] - robots) / robots
        return [record.stem, m["total_horizon_length"], m["complete"], m["planning_time_s"], floor]

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        return list(pool.map(one, missions))


def diff(before, after):
    a = json.loads(Path(before).read_text())
    b = json.loads(Path(after).read_text())
    logs = []
    for x, y in zip(a, b):
        logs.append(math.log(y[1] / x[1]))
        flag = "" if y[2] else "  INCOMPLETE"
        print(f"{x[0]:32s} {x[1]:6d} {y[1]:6d} {y[1] / x[1]:6.3f}{flag}")
    print(f"geometric mean {math.exp(sum(logs) / len(logs)):.3f}, highest {math.exp(max(logs)):.3f}")


def main():
    args = sys.argv[1:]
    if len(args) >= 5 and args[0] == "run":
        seeds = int(args[6]) if len(args) == 7 and args[5] == "--seeds" else 2
        run(args[1], args[2], args[3], args[4], seeds)
    elif len(args) == 3 and args[0] == "diff":
        diff(args[1], args[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
