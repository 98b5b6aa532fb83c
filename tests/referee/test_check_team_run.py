#!/usr/bin/env python3
"""rhocop validate and the independent referee (check_team_run.py) agree.

usage: test_check_team_run.py --rhocop PATH/TO/rhocop --data PATH/TO/data

Runs team missions of both schedules (mixed motion models, slow robots,
planning latency, breakdowns) and missions of identical robots through the
CLI, then asks both checkers about each record and about copies tampered
with in one place each: both must accept every record rhocop writes and
refuse every tampered copy. bench/idle_breakdown.py's split of each team
record's idle robot-ticks must add up to the record's robot_idle_share.
"""
import argparse
import copy
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "bench"))
import check_team_run  # noqa: E402
import idle_breakdown  # noqa: E402  (bench/idle_breakdown.py)

ARGS = None

MIXED_TEAM = """\
types:
  fast: {motion: turtlebot, durations: {forward: 1, rotate: 1, wait: 1}}
  slow: {motion: turtlebot, durations: {forward: 2, rotate: 1, wait: 1}}
  rover: {motion: grid, durations: {move: 1, wait: 1}}
robots:
  - {x: 2, y: 2, heading: S, type: fast}
  - {x: 12, y: 2, heading: E, type: slow}
  - {x: 2, y: 12, type: rover}
  - {x: 12, y: 12, heading: N, type: slow}
"""

# Every primitive of its own length, a sensor of its own, and a wait
# that outlasts a move: the synchronous step is its slowest primitive.
ODD_TEAM = """\
types:
  turner: {motion: turtlebot, durations: {forward: 1, rotate: 2, wait: 3}}
  crawler: {motion: turtlebot, durations: {forward: 3, rotate: 1, wait: 1},
            sensor: {range: 2, fov_deg: 180}}
  rover: {motion: grid, durations: {move: 2, wait: 2}}
robots:
  - {x: 1, y: 1, heading: S, type: turner}
  - {x: 6, y: 1, heading: E, type: crawler}
  - {x: 1, y: 6, type: rover}
  - {x: 6, y: 6, type: turner}
"""

EQUAL_TEAM = """\
types:
  slow: {motion: turtlebot, durations: {forward: 2, rotate: 1, wait: 1}}
  fast: {motion: turtlebot, durations: {forward: 1, rotate: 1, wait: 1}}
robots:
  - {x: 1, y: 1, heading: E, type: fast}
  - {x: 6, y: 1, heading: E, type: slow}
"""


class Checked:
    """A record on disk, its map, and what each checker says of it."""

    def __init__(self, name, path, map_path):
        self.name, self.path, self.map = name, path, map_path

    def referee(self, record=None):
        record = record if record is not None else check_team_run.read_record(self.path)
        return check_team_run.Referee(record, check_team_run.read_movingai(self.map)).run()

    def validate(self, record=None):
        path = self.path
        if record is not None:
            path = self.path + ".tampered.json"
            with open(path, "w", encoding="utf-8") as f:
                json.dump(record, f)
        done = subprocess.run([ARGS.rhocop, "validate", path, "--map", self.map],
                              capture_output=True, text=True, timeout=300)
        return done.returncode, done.stdout + done.stderr


class RefereeAgreement(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="rhocop-referee-")
        folder = cls.dir.name
        maps = os.path.join(ARGS.data, "maps", "movingai")
        small, room = os.path.join(maps, "empty-16-16.map"), os.path.join(maps, "room-32-32-4.map")
        tiny = os.path.join(maps, "empty-8-8.map")
        for name, text in (("mixed", MIXED_TEAM), ("odd", ODD_TEAM), ("equal", EQUAL_TEAM)):
            with open(os.path.join(folder, name + ".yaml"), "w", encoding="utf-8") as f:
                f.write(text)
        team = lambda name: ["--team", os.path.join(folder, name + ".yaml")]  # noqa: E731
        missions = {
            "mixed-sync": (small, team("mixed") + ["--plan-latency", "2"]),
            "mixed-async": (small, team("mixed") + ["--schedule", "async", "--plan-latency", "3"]),
            "mixed-async-breakdown": (small, team("mixed") + ["--schedule", "async",
                                                              "--fail", "1@4"]),
            "odd-sync-breakdown": (tiny, team("odd") + ["--plan-latency", "1", "--fail", "2@3"]),
            "odd-async": (tiny, team("odd") + ["--schedule", "async", "--plan-latency", "2"]),
            "odd-async-whole-team-breaks-down": (
                tiny, team("odd") + ["--schedule", "async", "--plan-latency", "3", "--fail", "0@1",
                                     "--fail", "1@1", "--fail", "2@2", "--fail", "3@2"]),
            "equal-async": (tiny, team("equal") + ["--schedule", "async"]),
            "identical-turtlebots": (room, ["--robots", "5", "--seed", "4"]),
            "identical-grid-breakdown": (room, ["--robots", "4", "--motion", "grid",
                                                "--fail", "1@20"]),
            "paper-preset": (small, ["--robots", "3", "--preset", "paper"]),
        }
        cls.records = {}
        for name, (map_path, extra) in missions.items():
            out = os.path.join(folder, name + ".json")
            done = subprocess.run([ARGS.rhocop, "run", "--map", map_path, "--out", out, "--quiet"]
                                  + extra, capture_output=True, text=True, timeout=600)
            # 0 complete, 3 incomplete (the breakdowns); anything else is a failure.
            if done.returncode not in (0, 3) or not os.path.exists(out):
                raise RuntimeError(f"{name}: rhocop run failed ({done.returncode}): "
                                   f"{done.stderr}")
            cls.records[name] = Checked(name, out, map_path)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_every_record_rhocop_writes_is_correct_by_both(self):
        for name, r in self.records.items():
            with self.subTest(record=name):
                self.assertEqual(r.referee(), [])
                code, text = r.validate()
                self.assertEqual(code, 0, text)

    def test_the_records_are_of_the_kinds_they_should_be(self):
        formats = {n: check_team_run.read_record(r.path)["format"] for n, r in self.records.items()}
        self.assertEqual(formats["mixed-async"], "rhocop-run/2")
        self.assertEqual(formats["identical-turtlebots"], "rhocop-run/1")
        whole = check_team_run.read_record(self.records["odd-async-whole-team-breaks-down"].path)
        self.assertFalse(whole["metrics"]["complete"])
        self.assertEqual(sorted(whole["horizons"][-1].get("failed", [])), [0, 1, 2, 3])

    def test_the_idle_breakdown_adds_up_to_the_records_idle_share(self):
        # bench/idle_breakdown.py re-derives idle from the timelines: its
        # parts sum to the recorder's robot_idle_share on every schedule.
        for name, r in self.records.items():
            record = check_team_run.read_record(r.path)
            if record["format"] != "rhocop-run/2":
                continue
            with self.subTest(record=name):
                makespan, parts = idle_breakdown.breakdown(record)
                self.assertTrue(all(p >= 0 for p in parts), parts)
                self.assertAlmostEqual(sum(parts) / (makespan * len(record["robots"])),
                                       record["metrics"]["robot_idle_share"], places=9)

    def assert_both_refuse(self, name, tamper):
        r = self.records[name]
        record = check_team_run.read_record(r.path)
        tampered = copy.deepcopy(record)
        tamper(tampered)
        self.assertNotEqual(tampered, record, "the tamper changed nothing")
        self.assertNotEqual(r.referee(tampered), [], "the referee accepts it")
        code, text = r.validate(tampered)
        self.assertNotEqual(code, 0, "rhocop validate accepts it: " + text)

    def test_tampered_team_records_are_refused_by_both(self):
        def slow_robot(rec):
            return next(i for i, r in enumerate(rec["robots"]) if r["type"] == "slow")

        def first_move(rec, r):
            t = rec["trajectories"][r]
            return next(k for k in range(1, len(t)) if t[k] != t[k - 1])

        def slow_move_a_tick_sooner(rec):
            r = slow_robot(rec)
            k = first_move(rec, r)
            rec["trajectories"][r][k - 1] = rec["trajectories"][r][k]
            rec["timeline"][r][1][0] -= 1

        def timeline_tick_late(rec):
            rec["timeline"][0][1][0] += 1

        def makespan(rec):
            rec["metrics"]["makespan_ticks"] += 1

        def idle(rec):
            rec["metrics"]["robot_idle_share"] += 0.01

        def planner_busy(rec):
            rec["metrics"]["planner_busy_share"] *= 0.5

        def plan_start(rec):
            rec["horizons"][1]["plan_start_tick"] += 1

        def continuing_loses_a_robot(rec):
            h = next(h for h in rec["horizons"] if h["continuing"])
            h["continuing"].pop()

        def slow_type_made_fast(rec):
            t = next(t for t in rec["team"]["types"] if t["name"] == "slow")
            t["durations"]["forward"] = 1

        def step_end(rec):
            rec["team"]["step_end_ticks"][-1] += 1

        def robot_of_another_type(rec):
            rec["robots"][1]["type"] = "fast"

        def latency(rec):
            rec["team"]["plan_latency_ticks"] += 1

        cases = {
            "mixed-async": [slow_move_a_tick_sooner, timeline_tick_late, makespan, idle,
                            planner_busy, plan_start, continuing_loses_a_robot,
                            slow_type_made_fast, robot_of_another_type, latency],
            "mixed-sync": [timeline_tick_late, makespan, idle, planner_busy, slow_type_made_fast,
                           step_end, robot_of_another_type, latency],
        }
        for name, tampers in cases.items():
            for tamper in tampers:
                with self.subTest(record=name, tamper=tamper.__name__):
                    self.assert_both_refuse(name, tamper)

    def test_tampered_records_of_identical_robots_are_refused_by_both(self):
        def team_on_a_version_1_record(rec):
            rec["team"] = {"schedule": "sync", "plan_latency_ticks": 0, "types": [],
                           "step_end_ticks": []}

        def covered(rec):
            rec["metrics"]["covered_cells"] -= 1

        def swap_two_robots_at_the_start(rec):
            t = rec["trajectories"]
            t[0][1], t[1][1] = t[1][0], t[0][0]

        def failed_robot_forgotten(rec):
            rec["horizons"][-1]["failed"] = []

        cases = {"identical-turtlebots": [team_on_a_version_1_record, covered,
                                          swap_two_robots_at_the_start],
                 "identical-grid-breakdown": [failed_robot_forgotten, covered]}
        for name, tampers in cases.items():
            for tamper in tampers:
                with self.subTest(record=name, tamper=tamper.__name__):
                    self.assert_both_refuse(name, tamper)

    def handmade(self, slow_starts_at):
        """Two robots in a row facing east on the asynchronous schedule: the
        fast one ahead leaves at tick 0, the slow one behind starts its
        2-tick move into the cell it leaves at `slow_starts_at`."""
        r = self.records["equal-async"]
        rec = check_team_run.read_record(r.path)
        fast, slow = [1, 1, "E"], [0, 1, "E"]
        moved_fast, moved_slow = [2, 1, "E"], [1, 1, "E"]
        total = slow_starts_at + 2
        rec["robots"] = [{"id": 0, "start": fast, "type": "fast"},
                         {"id": 1, "start": slow, "type": "slow"}]
        rec["trajectories"] = [[fast] + [moved_fast] * total,
                               [slow] * (slow_starts_at + 2) + [moved_slow]]
        rec["timeline"] = [[[0] + fast, [1] + moved_fast],
                           [[0] + slow, [total] + moved_slow]]
        rec["initial_known"] = [[x, y, 0] for y in range(8) for x in range(8)]
        rec["horizons"] = [{"index": 0, "length": total,
                            "clusters": [{"robots": [0, 1], "box": [0, 0, 7, 7], "active": [0, 1],
                                          "dormant": [], "status": "optimal"}],
                            "dropped": [], "continuing": [], "plan_start_tick": 0,
                            "planning_time_s": 0.0, "covered_cells": 3, "discovered": [],
                            "fallbacks": 0}]
        rec["team"]["plan_latency_ticks"] = 0
        rec["team"]["step_end_ticks"] = list(range(1, total + 1))
        m = rec["metrics"]
        m.update(iterations=1, planning_time_s=0.0, total_horizon_length=total,
                 avg_path_length=1.0, total_path_length=2, covered_cells=3,
                 reachable_free_cells=64, coverage_ratio=3 / 64, complete=False,
                 makespan_ticks=total, robot_idle_share=1 - 3 / (2 * total),
                 planner_busy_share=0.0)
        m.pop("behaviour", None)
        return r, rec

    def test_a_cell_held_by_a_slow_move_before_it_shows(self):
        # Starting at tick 1 the slow robot enters a cell the fast one has
        # left: correct. Starting at tick 0 it holds that cell while the
        # fast robot is still in it, though no step of the trajectories
        # puts two robots in one cell.
        r, rec = self.handmade(slow_starts_at=1)
        self.assertEqual(r.referee(rec), [])
        code, text = r.validate(rec)
        self.assertEqual(code, 0, text)
        r, rec = self.handmade(slow_starts_at=0)
        problems = r.referee(rec)
        self.assertTrue(any("both hold cell [1, 1]" in p for p in problems), problems)
        code, text = r.validate(rec)
        self.assertNotEqual(code, 0, text)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--rhocop", required=True)
    parser.add_argument("--data", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
