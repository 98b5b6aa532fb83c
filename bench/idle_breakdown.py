#!/usr/bin/env python3
"""Where the idle robot-ticks of team missions went (docs/benchmarks.md,
"Teams in ticks"):

    idle_breakdown.py RUN.json ...

Reads `rhocop-run/2` records and splits each one's `robot_idle_share`
(robot-ticks in which a robot ran no move or rotation, over robots x
makespan) by when the robot stood: before its first move (waiting for the
first plan), in a pause of at most SHORT ticks between two moves (giving
way to another robot, mostly), in a longer pause (a robot with no work
near it), and after its last move (the end of the mission; all of the
mission for a robot that never moves). Prints one
line per record and, for several, the shares over all of them together.
"""
import json
import sys

SHORT = 4  # ticks; a longer pause between moves is a robot without work


def primitive_ticks(durations, before, after):
    """The ticks of the move or turn that took a robot from `before` to
    `after` (timeline entries [tick, x, y(, H)])."""
    if (before[1], before[2]) != (after[1], after[2]):
        return durations.get("forward", durations.get("move", 1))
    return durations.get("rotate", 1)


def breakdown(doc):
    """(makespan, [start, short, long, tail] robot-ticks) of one record."""
    if not str(doc.get("format", "")).endswith("/2"):
        raise ValueError("not a rhocop-run/2 record (a /1 record has no timeline)")
    types = {t["name"]: t["durations"] for t in doc["team"]["types"]}
    makespan = doc["metrics"]["makespan_ticks"]
    parts = [0, 0, 0, 0]
    for robot, timeline in zip(doc["robots"], doc["timeline"]):
        durations = types[robot["type"]]
        free_since = 0  # the tick the robot's last primitive ended
        for before, after in zip(timeline, timeline[1:]):
            begun = after[0] - primitive_ticks(durations, before, after)
            pause = begun - free_since
            if free_since == 0:
                parts[0] += pause
            elif pause <= SHORT:
                parts[1] += pause
            else:
                parts[2] += pause
            free_since = after[0]
        parts[3] += makespan - free_since  # all of it for a robot that never moved
    return makespan, parts


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    names = ("first plan", f"pauses <= {SHORT}", "longer pauses", "after the last move")
    total = [0, 0, 0, 0]
    robot_ticks = 0
    for path in sys.argv[1:]:
        try:
            doc = json.loads(open(path, encoding="utf-8").read())
            makespan, parts = breakdown(doc)
        except (OSError, ValueError, KeyError, TypeError) as error:
            sys.exit(f"idle_breakdown: {path}: {error}")
        ticks = makespan * len(doc["robots"])
        robot_ticks += ticks
        total = [a + b for a, b in zip(total, parts)]
        shares = ", ".join(f"{n} {p / ticks:.3f}" for n, p in zip(names, parts))
        print(f"{path}: makespan {makespan}, idle {sum(parts) / ticks:.3f} "
              f"(record {doc['metrics']['robot_idle_share']:.3f}): {shares}")
    if len(sys.argv) > 2:
        shares = ", ".join(f"{n} {p / robot_ticks:.3f}" for n, p in zip(names, total))
        print(f"all {len(sys.argv) - 1}: idle {sum(total) / robot_ticks:.3f}: {shares}")


if __name__ == "__main__":
    main()
