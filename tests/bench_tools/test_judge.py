#!/usr/bin/env python3
"""bench/judge.py: the sign test over paired missions, which seeds two
results ran, and the fleets that leave a depot; and bench/movingai.py,
the map reader the bench scripts share."""
import argparse
import contextlib
import io
import json
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import judge  # noqa: E402
import movingai  # noqa: E402


def result(empty, peer, makespans, held_out):
    return {"seeds": len(makespans),
            "empty": {"empty-16-16 R4": empty},
            "peer": {"thl": peer},
            "teams": {"room async": {"makespan_ticks": makespans,
                                     "robot_idle_share": [m / 1000 for m in makespans]}},
            "held_out": [[f"cave-32-R8-s{k}", thl, True, 0.1, 10.0]
                         for k, thl in enumerate(held_out)]}


class SignTest(unittest.TestCase):
    def test_a_lopsided_split_is_unlikely_by_chance(self):
        # 9 fewer, 1 more: p = 2 (C(10,0) + C(10,1)) / 2^10.
        pairs = [(10, 9)] * 9 + [(10, 11)]
        fewer, more, same, p = judge.sign_test(pairs)
        self.assertEqual((fewer, more, same), (9, 1, 0))
        self.assertAlmostEqual(p, 22 / 1024)

    def test_an_even_split_and_ties_are_chance(self):
        self.assertEqual(judge.sign_test([(5, 4), (5, 6), (5, 5)]), (1, 1, 1, 1.0))
        self.assertEqual(judge.sign_test([(3, 3)] * 4), (0, 0, 4, 1.0))

    def test_more_steps_after_counts_against(self):
        fewer, more, _, p = judge.sign_test([(10, 12)] * 8)
        self.assertEqual((fewer, more), (0, 8))
        self.assertAlmostEqual(p, 2 / 256)


class PairedMissions(unittest.TestCase):
    def test_every_set_pairs_the_same_missions(self):
        a = result([80, 90], {"x": 50, "y": 60}, [200, 210], [100, 120, 130])
        b = result([81, 89], {"x": 49, "y": 60}, [199, 215], [100, 110, 140])
        sets = judge.paired_missions(a, b)
        self.assertEqual(sets["empty rows"], [(80, 81), (90, 89)])
        self.assertEqual(sorted(sets["peer"]), [(50, 49), (60, 60)])
        self.assertEqual(sets["teams (makespan)"], [(200, 199), (210, 215)])
        self.assertEqual(sets["teams (idle)"], [(0.2, 0.199), (0.21, 0.215)])
        self.assertEqual(sets["held out"], [(100, 100), (120, 110), (130, 140)])


class SeedRange(unittest.TestCase):
    def test_fresh_seeds_are_not_the_usual_ones(self):
        usual = result([80, 90], {}, [200, 210], [])
        fresh = dict(usual, first_seed=13)
        self.assertEqual(judge.seed_range(usual), "1-2")  # written before --first-seed
        self.assertEqual(judge.seed_range(fresh), "13-14")
        self.assertNotEqual(judge.seed_range(usual), judge.seed_range(fresh))


class Diff(unittest.TestCase):
    def diff(self, a, b):
        with tempfile.TemporaryDirectory() as tmp:
            paths = [Path(tmp) / "a.json", Path(tmp) / "b.json"]
            for path, result_ in zip(paths, (a, b)):
                full = dict(result_, peer=dict(result_["peer"], geometric_mean=0.8, highest=0.9))
                path.write_text(json.dumps(full))
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                judge.diff(argparse.Namespace(before=str(paths[0]), after=str(paths[1])))
            return out.getvalue()

    def test_results_of_the_same_seeds_are_paired(self):
        a = result([80, 90], {"x": 50}, [200, 210], [100, 120])
        b = result([79, 89], {"x": 50}, [201, 210], [90, 120])
        text = self.diff(a, b)
        self.assertIn("empty rows, missions         2 fewer, 0 more, 0 the same", text)
        self.assertIn("held out, after / before     gm 0.949", text)

    def test_results_of_other_seeds_are_not(self):
        a = result([80, 90], {"x": 50}, [200, 210], [100, 120])
        b = dict(result([79, 89], {"x": 50}, [201, 210], [90, 120]), first_seed=13)
        text = self.diff(a, b)
        self.assertIn("(no pairing: seeds 1-2 against 13-14)", text)
        self.assertNotIn("sign test", text)
        self.assertNotIn("after / before", text)

    def test_results_of_other_held_out_missions_are_not(self):
        a = result([80, 90], {"x": 50}, [200, 210], [100, 120])
        b = result([79, 89], {"x": 50}, [201, 210], [90, 120])
        b["held_out"][1][0] = "cave-32-R8-s14"
        text = self.diff(a, b)
        self.assertIn("(no pairing: the held-out missions are not the same ones)", text)
        self.assertNotIn("sign test", text)

    def test_results_from_before_the_depots_pair_the_rest(self):
        a = result([80, 90], {"x": 50}, [200, 210], [100, 120])
        b = result([79, 89], {"x": 50}, [201, 210], [90, 120])
        text = self.diff(a, b)
        self.assertNotIn("depots", text)
        b["depots"] = [["empty-64-64-R16-depot-s1", 300, True, 0.1, 255.0]]
        self.assertIn("(no pairing: one result has the depots and the other not)",
                      self.diff(a, b))
        a["depots"] = [["empty-64-64-R16-depot-s1", 330, True, 0.1, 255.0]]
        text = self.diff(a, b)
        self.assertIn("depots, after / before       gm 0.909", text)
        self.assertIn("depots, missions             1 fewer, 0 more, 0 the same", text)


class DepotStarts(unittest.TestCase):
    def test_a_fleet_packed_round_a_cell_of_the_seed(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "m.map"
            path.write_text("type octile\nheight 4\nwidth 6\nmap\n"
                            "..@...\n..@...\n......\n@@@@@.\n")
            text = judge.depot_starts(path, 5, 3)
            self.assertEqual(text, judge.depot_starts(path, 5, 3))  # the seed's alone
            cells = [tuple(map(int, line.split()[:2])) for line in text.splitlines()]
            self.assertTrue(all(line.endswith(" S") for line in text.splitlines()))
            self.assertEqual(len(set(cells)), 5)
            free = {(x, y) for y, row in enumerate(["..@...", "..@...", "......", "@@@@@."])
                    for x, ch in enumerate(row) if ch == "."}
            self.assertTrue(set(cells) <= free)
            # Each cell after the first is next to an earlier one: a packed fleet.
            for k, (x, y) in enumerate(cells[1:], 1):
                self.assertTrue(any(abs(x - a) + abs(y - b) == 1 for a, b in cells[:k]))
            with self.assertRaises(SystemExit):
                judge.depot_starts(path, 30, 3)


class MovingAiMaps(unittest.TestCase):
    def test_free_cells_whatever_the_order_of_the_header(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "m.map"
            # Width before height, as some tools write it; G is free
            # ground, @ and T are not.
            path.write_text("type octile\nwidth 3\nheight 2\nmap\n.G@\nT..\n")
            self.assertEqual(movingai.read_map(path),
                             [[True, True, False], [False, True, True]])


if __name__ == "__main__":
    unittest.main()
