#!/usr/bin/env python3
"""A second, independent referee for rhocop's mission records.

usage: check_team_run.py RUN.json --map MAP.map [--quiet]

Reads a `rhocop-run/2` record (a team mission: robot types, a clock in
ticks, the synchronous or the asynchronous schedule) or a `rhocop-run/1`
record and checks it against the true map, by the rules of the run format
(the rhocop-run/1 spec, restated in docs/run-record.md) and of
docs/run-record.md's "rhocop-run/2" section. It is written from those pages
alone and shares no code with rhocop: `rhocop validate` and this script
must agree on every record.

Exits 0 when the record is correct, 1 when it is not (each problem on a
line of its own), 2 when the record or the map cannot be read.
"""
import argparse
import json
import math
import sys
from collections import deque

STEP = {"N": (0, -1), "E": (1, 0), "S": (0, 1), "W": (-1, 0)}
TURNS = {"N": ("E", "W"), "E": ("S", "N"), "S": ("W", "E"), "W": ("N", "S")}
DURATION_KEYS = {"turtlebot": ("forward", "rotate", "wait"), "grid": ("move", "wait")}
INT32 = 2**31


class Unreadable(Exception):
    """The record or the map is not something this referee can read."""


def strict_object(pairs):
    seen = set()
    for key, _ in pairs:
        if key in seen:
            raise ValueError(f"the key {key!r} appears twice in one object")
        seen.add(key)
    return dict(pairs)


def refuse_constant(name):
    raise ValueError(f"{name} is not a JSON number")


def read_record(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f, object_pairs_hook=strict_object, parse_constant=refuse_constant)
    except (OSError, ValueError) as e:
        raise Unreadable(f"{path}: {e}") from e


def read_movingai(path):
    """The map's free cells, free[y][x], from a MovingAI .map file."""
    try:
        with open(path, encoding="ascii") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise Unreadable(f"{path}: {e}") from e
    size = {}
    body = None
    for n, line in enumerate(lines):
        words = line.split()
        if len(words) == 1 and words[0].lower() == "map":
            body = n + 1
            break
        if len(words) == 2 and words[0].lower() in ("width", "height"):
            size[words[0].lower()] = int(words[1])
    if body is None or "width" not in size or "height" not in size:
        raise Unreadable(f"{path}: not a MovingAI map (no width, height and map lines)")
    rows = lines[body:body + size["height"]]
    if len(rows) != size["height"] or any(len(r) < size["width"] for r in rows):
        raise Unreadable(f"{path}: fewer rows or columns than the header says")
    return [[ch in ".GS" for ch in row[:size["width"]]] for row in rows]


def is_int(v):
    return isinstance(v, int) and not isinstance(v, bool) and -INT32 <= v < INT32


def is_time(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0


class Referee:
    def __init__(self, record, free):
        self.rec = record
        self.free = free
        self.height = len(free)
        self.width = len(free[0]) if free else 0
        self.problems = []

    def fail(self, message):
        self.problems.append(message)

    # --- reading the record's shapes -------------------------------------

    def field(self, obj, key, where):
        if not isinstance(obj, dict) or key not in obj:
            raise Unreadable(f"{where}: no '{key}'")
        return obj[key]

    def state(self, v, model, where):
        """(x, y, heading or None) from a state, or raises Unreadable."""
        n = 3 if model == "turtlebot" else 2
        if not isinstance(v, list) or len(v) != n or not all(is_int(c) for c in v[:2]):
            raise Unreadable(f"{where}: {json.dumps(v)} is not a {model} state")
        if model == "turtlebot" and v[2] not in STEP:
            raise Unreadable(f"{where}: heading {v[2]!r} is not N, E, S or W")
        return (v[0], v[1], v[2] if model == "turtlebot" else None)

    def is_free(self, x, y):
        return 0 <= x < self.width and 0 <= y < self.height and self.free[y][x]

    # --- the checks ------------------------------------------------------

    def run(self):
        rec = self.rec
        fmt = self.field(rec, "format", "record")
        if fmt not in ("rhocop-run/1", "rhocop-run/2"):
            raise Unreadable(f"format {fmt!r} is neither rhocop-run/1 nor rhocop-run/2")
        self.team_record = fmt == "rhocop-run/2"
        if not self.team_record and ("team" in rec or "timeline" in rec):
            self.fail("a rhocop-run/1 record has a team or a timeline: those are rhocop-run/2's")
        m = self.field(rec, "map", "record")
        if m.get("width") != self.width or m.get("height") != self.height:
            self.fail(f"map is {m.get('width')} x {m.get('height')} in the record, "
                      f"{self.width} x {self.height} in the map file")
        self.read_robots()
        self.read_trajectories()
        self.check_states_and_steps()
        self.check_steps_apart()
        self.check_horizons()
        self.check_knowledge()
        if self.team_record:
            self.check_team()
        self.check_metrics()
        return self.problems

    def read_robots(self):
        rec = self.rec
        robots = self.field(rec, "robots", "record")
        model = self.field(rec, "motion_model", "record")
        self.types = {}
        if self.team_record:
            team = self.field(rec, "team", "record")
            for i, t in enumerate(self.field(team, "types", "team")):
                name = self.field(t, "name", f"team.types[{i}]")
                if name in self.types:
                    self.fail(f"team.types: the type {name!r} is named twice")
                self.types[name] = t
        self.models = []
        self.robot_types = []
        for i, r in enumerate(robots):
            if r.get("id") != i:
                self.fail(f"robots[{i}].id is {r.get('id')!r}, not {i}")
            if self.team_record:
                tname = self.field(r, "type", f"robots[{i}]")
                if tname not in self.types:
                    raise Unreadable(f"robots[{i}].type {tname!r} is none of team.types")
                self.robot_types.append(self.types[tname])
                self.models.append(self.types[tname].get("motion"))
            else:
                self.models.append(model)
        if model == "mixed":
            if not self.team_record:
                self.fail("motion_model 'mixed' is only for rhocop-run/2 team records")
        elif model not in DURATION_KEYS:
            raise Unreadable(f"motion_model {model!r} is not turtlebot, grid or mixed")
        if self.team_record and model != "mixed":
            # A type no robot has may move either way.
            used = {r.get("type") for r in robots}
            for name, t in self.types.items():
                if name in used and t.get("motion") != model:
                    self.fail(f"team.types: {name!r} moves as {t.get('motion')!r} in a "
                              f"{model} record")
        for i, m in enumerate(self.models):
            if m not in DURATION_KEYS:
                raise Unreadable(f"robot {i}'s motion {m!r} is not turtlebot or grid")
        self.starts = [self.state(self.field(r, "start", f"robots[{i}]"), self.models[i],
                                  f"robots[{i}].start") for i, r in enumerate(robots)]

    def read_trajectories(self):
        rec = self.rec
        horizons = self.field(rec, "horizons", "record")
        self.lengths = []
        for k, h in enumerate(horizons):
            length = self.field(h, "length", f"horizons[{k}]")
            if not is_int(length) or length < 1:
                raise Unreadable(f"horizons[{k}].length {length!r} is not a whole number >= 1")
            if h.get("index") != k:
                self.fail(f"horizons[{k}].index is {h.get('index')!r}, not {k}")
            self.lengths.append(length)
        self.total = sum(self.lengths)
        self.first_step = []
        step = 0
        for length in self.lengths:
            self.first_step.append(step)
            step += length
        trajs = self.field(rec, "trajectories", "record")
        if len(trajs) != len(self.starts):
            raise Unreadable(f"{len(trajs)} trajectories for {len(self.starts)} robots")
        self.traj = []
        for i, t in enumerate(trajs):
            if len(t) != self.total + 1:
                raise Unreadable(f"trajectories[{i}] has {len(t)} states, not total horizon "
                                 f"length + 1 = {self.total + 1}")
            self.traj.append([self.state(s, self.models[i], f"trajectories[{i}][{k}]")
                              for k, s in enumerate(t)])
            if self.traj[i][0] != self.starts[i]:
                self.fail(f"trajectories[{i}] starts at {list(self.traj[i][0])}, not at the "
                          f"robot's start")

    @staticmethod
    def primitive(model, a, b):
        """'wait', 'rotate' or 'forward' for the step a -> b, None if it is none."""
        if a == b:
            return "wait"
        (ax, ay, ah), (bx, by, bh) = a, b
        if model == "grid":
            return "forward" if abs(ax - bx) + abs(ay - by) == 1 else None
        if (ax, ay) == (bx, by):
            return "rotate" if bh in TURNS[ah] else None
        dx, dy = STEP[ah]
        return "forward" if (bx, by, bh) == (ax + dx, ay + dy, ah) else None

    def check_states_and_steps(self):
        """Rules 1 and 2."""
        self.prims = []
        for i, t in enumerate(self.traj):
            for k, (x, y, _) in enumerate(t):
                if not self.is_free(x, y):
                    self.fail(f"robot {i} at step {k} is at [{x}, {y}], not a free cell of "
                              f"the map")
                    break
            prims = []
            for k in range(self.total):
                p = self.primitive(self.models[i], t[k], t[k + 1])
                if p is None:
                    self.fail(f"robot {i}: step {k} from {list(t[k])} to {list(t[k + 1])} is "
                              f"no {self.models[i]} primitive")
                    p = "forward"
                prims.append(p)
            self.prims.append(prims)

    def check_steps_apart(self):
        """Rule 3: at each step the cells robots occupy or sweep are disjoint."""
        for k in range(self.total):
            holder = {}
            for i, t in enumerate(self.traj):
                cells = {t[k][:2], t[k + 1][:2]}
                for c in cells:
                    if c in holder:
                        self.fail(f"step {k}: robots {holder[c]} and {i} both hold cell "
                                  f"{list(c)}")
                    holder[c] = i

    def robot_list(self, obj, key, where):
        v = obj.get(key, [])
        if not isinstance(v, list) or not all(is_int(r) and 0 <= r < len(self.traj) for r in v):
            raise Unreadable(f"{where}.{key} is not a list of robot ids")
        if len(set(v)) != len(v):
            self.fail(f"{where}.{key} names a robot twice")
        return v

    def still(self, r, k):
        s = self.first_step[k]
        return all(self.traj[r][j] == self.traj[r][s] for j in range(s, s + self.lengths[k] + 1))

    def check_horizons(self):
        asynchronous = self.schedule() == "async"
        dropped_before, failed_before = set(), set()
        for k, h in enumerate(self.rec["horizons"]):
            dropped = self.robot_list(h, "dropped", f"horizons[{k}]")
            failed = self.robot_list(h, "failed", f"horizons[{k}]")
            continuing = self.robot_list(h, "continuing", f"horizons[{k}]")
            if not asynchronous and ("continuing" in h or "plan_start_tick" in h):
                self.fail(f"horizons[{k}] has continuing or plan_start_tick, which only the "
                          f"asynchronous schedule has")
            listed = list(dropped) + list(failed) + list(continuing)
            boxes = []
            for j, c in enumerate(self.field(h, "clusters", f"horizons[{k}]")):
                where = f"horizons[{k}].clusters[{j}]"
                robots = self.robot_list(c, "robots", where)
                if not robots:
                    self.fail(f"{where} has no robot")
                active = self.robot_list(c, "active", where)
                dormant = self.robot_list(c, "dormant", where)
                if sorted(active + dormant) != sorted(robots):
                    self.fail(f"{where}: active and dormant are not its robots")
                for r in dormant:
                    if not self.still(r, k):
                        self.fail(f"{where}: dormant robot {r} moves")
                box = c.get("box")
                if not isinstance(box, list) or len(box) != 4 or not all(map(is_int, box)):
                    raise Unreadable(f"{where}.box is not four integers")
                x0, y0, x1, y1 = box
                s = self.first_step[k]
                for r in robots:
                    for x, y, _ in self.traj[r][s:s + self.lengths[k] + 1]:
                        if not (x0 <= x <= x1 and y0 <= y <= y1):
                            self.fail(f"{where}: robot {r} leaves its box for [{x}, {y}]")
                            break
                for other in boxes:
                    if x0 <= other[2] and other[0] <= x1 and y0 <= other[3] and other[1] <= y1:
                        self.fail(f"{where}: its box overlaps another of the horizon")
                boxes.append(box)
                listed += robots
            if sorted(listed) != list(range(len(self.traj))):
                held = "clusters, dropped, failed and continuing" if asynchronous else \
                    "clusters, dropped and failed"
                self.fail(f"horizons[{k}]: {held} do not hold every robot exactly once")
            for r in set(dropped) | set(failed):
                if not self.still(r, k):
                    self.fail(f"horizons[{k}]: robot {r} moves while dropped or failed")
            if not dropped_before <= set(dropped):
                self.fail(f"horizons[{k}]: a dropped robot is no longer dropped")
            if not failed_before <= set(failed):
                self.fail(f"horizons[{k}]: a failed robot is no longer failed")
            dropped_before, failed_before = set(dropped), set(failed)
            if not is_time(h.get("planning_time_s")):
                self.fail(f"horizons[{k}].planning_time_s is not a finite time >= 0")
        self.failed_at_end = failed_before

    def known_cells(self, cells, where, known):
        for c in cells:
            if not (isinstance(c, list) and len(c) == 3 and all(map(is_int, c))
                    and c[2] in (0, 1)):
                raise Unreadable(f"{where}: {json.dumps(c)} is not [x, y, 0|1]")
            x, y, obstacle = c
            if not (0 <= x < self.width and 0 <= y < self.height):
                self.fail(f"{where}: cell [{x}, {y}] is outside the map")
                continue
            if (x, y) in known:
                self.fail(f"{where}: cell [{x}, {y}] is known already")
            if (obstacle == 0) != self.free[y][x]:
                truth = "free" if obstacle == 0 else "an obstacle"
                self.fail(f"{where}: cell [{x}, {y}] is not {truth} on the map")
            known[(x, y)] = obstacle

    def check_knowledge(self):
        """Rule 4, and discoveries within the sensor's reach."""
        rec = self.rec
        known = {}
        self.known_cells(self.field(rec, "initial_known", "record"), "initial_known", known)
        if rec.get("mode") in ("ideal", "total") and len(known) != self.width * self.height:
            self.fail(f"initial_known of a {rec.get('mode')} mission does not hold every cell")
        sensor = self.field(self.field(rec, "config", "record"), "sensor", "config")
        reach = sensor.get("range", 0) + 1.5
        for k, h in enumerate(rec["horizons"]):
            s = self.first_step[k]
            for r, t in enumerate(self.traj):
                for j in range(s, s + self.lengths[k]):
                    if t[j + 1][:2] != t[j][:2] and known.get(t[j + 1][:2]) != 0:
                        self.fail(f"robot {r} enters [{t[j + 1][0]}, {t[j + 1][1]}] at step "
                                  f"{j + 1}, not known free before horizon {k}")
            found = h.get("discovered", [])
            self.known_cells(found, f"horizons[{k}].discovered", known)
            for x, y, _ in found:
                near = any(math.hypot(x - t[j][0], y - t[j][1]) <= reach
                           for t in self.traj for j in range(s, s + self.lengths[k] + 1))
                if not near:
                    self.fail(f"horizons[{k}]: [{x}, {y}] was discovered beyond every robot's "
                              f"sensor range")

    # --- the team and its clock ------------------------------------------

    def schedule(self):
        return self.rec.get("team", {}).get("schedule") if self.team_record else None

    def check_team(self):
        team = self.rec["team"]
        schedule = team.get("schedule")
        if schedule not in ("sync", "async"):
            raise Unreadable(f"team.schedule {schedule!r} is neither sync nor async")
        latency = team.get("plan_latency_ticks")
        if not is_int(latency) or latency < 0:
            raise Unreadable("team.plan_latency_ticks is not a whole number >= 0")
        farthest = self.rec["config"]["sensor"].get("range", 0)
        for name, t in self.types.items():
            motion = t.get("motion")
            if motion not in DURATION_KEYS:
                raise Unreadable(f"team.types {name!r}: motion {motion!r} is not turtlebot or grid")
            d = t.get("durations", {})
            if sorted(d) != sorted(DURATION_KEYS[motion]) or \
                    not all(is_int(v) and v >= 1 for v in d.values()):
                self.fail(f"team.types {name!r}: durations must be "
                          f"{', '.join(DURATION_KEYS[motion])}, whole ticks >= 1")
            sensor = t.get("sensor", {})
            if not isinstance(sensor.get("range"), int) or sensor.get("range") > farthest:
                self.fail(f"team.types {name!r}: its sensor reaches farther than config.sensor")
            if sensor.get("obstacles", "face") != "face":
                self.fail(f"team.types {name!r}: sensor.obstacles is 'face' or absent")
            for key, v in t.get("costs", {}).items():
                if key not in ("move", "rotate", "wait") or not is_time(v):
                    self.fail(f"team.types {name!r}: cost {key!r} is not a move, rotate or wait "
                              f"cost >= 0")
        ends = team.get("step_end_ticks")
        if not isinstance(ends, list) or not all(map(is_int, ends)):
            raise Unreadable("team.step_end_ticks is not a list of ticks")
        if schedule == "sync":
            self.clock_sync(latency, ends)
        else:
            self.clock_async(latency, ends)
        self.check_timeline()
        self.check_held_cells()

    def ticks(self, r, primitive):
        d = self.robot_types[r]["durations"]
        if primitive == "forward":
            return d["forward" if self.models[r] == "turtlebot" else "move"]
        return d[primitive]

    def clock_sync(self, latency, ends):
        """Each step as long as its slowest primitive, the latency before every horizon."""
        expected, timeline = [], [[(0, s)] for s in self.starts]
        self.moves = [[] for _ in self.traj]  # per robot (begin, end, pre, post)
        tick = 0
        for k, length in enumerate(self.lengths):
            tick += latency
            for j in range(self.first_step[k], self.first_step[k] + length):
                longest = 0
                for r, t in enumerate(self.traj):
                    p = self.prims[r][j]
                    d = self.ticks(r, p)
                    longest = max(longest, d)
                    if p != "wait":
                        timeline[r].append((tick + d, t[j + 1]))
                        self.moves[r].append((tick, tick + d, t[j], t[j + 1]))
                tick += longest
                expected.append(tick)
        if ends != expected:
            self.fail("team.step_end_ticks are not what the steps' durations and the latency "
                      "imply on the synchronous schedule")
        self.expected_timeline = timeline
        self.makespan = expected[-1] if expected else 0

    def clock_async(self, latency, ends):
        """A step is a tick; requests and plans by the latency."""
        if ends != list(range(1, self.total + 1)):
            self.fail("team.step_end_ticks of an asynchronous record are not 1, 2, ..., total "
                      "horizon length")
        self.makespan = self.total
        timeline = [[(0, s)] for s in self.starts]
        self.moves = [[] for _ in self.traj]
        starts = []
        for k, h in enumerate(self.rec["horizons"]):
            start = h.get("plan_start_tick")
            if not is_int(start):
                raise Unreadable(f"horizons[{k}].plan_start_tick is not a tick")
            expected = latency if k == 0 else self.first_step[k]
            if start != expected:
                self.fail(f"horizons[{k}].plan_start_tick is {start}, not {expected}")
            if k > 0 and start - latency < starts[-1]:
                self.fail(f"horizons[{k}]: the planner was asked at tick {start - latency}, "
                          f"before the previous plans started at {starts[-1]}")
            starts.append(start)
        first_plan = starts[0] if starts else 0
        for r, t in enumerate(self.traj):
            for j in range(self.total):
                p = self.prims[r][j]
                if p == "wait":
                    continue
                d = self.ticks(r, p)
                begin = j + 1 - d
                if begin < 0 or any(t[i] != t[j] for i in range(begin, j)):
                    self.fail(f"robot {r}: its {p} to {list(t[j + 1])} at tick {j + 1} did not "
                              f"take its type's {d} ticks in the state before")
                if begin < first_plan:
                    self.fail(f"robot {r} moves at tick {begin}, before the first plans start "
                              f"at {first_plan}")
                timeline[r].append((j + 1, t[j + 1]))
                self.moves[r].append((max(begin, 0), j + 1, t[j], t[j + 1]))
        self.expected_timeline = timeline

    def check_timeline(self):
        lines = self.field(self.rec, "timeline", "record")
        if len(lines) != len(self.traj):
            raise Unreadable(f"timeline has {len(lines)} robots, not {len(self.traj)}")
        for r, line in enumerate(lines):
            got = []
            for n, e in enumerate(line):
                if not isinstance(e, list) or not e or not is_int(e[0]):
                    raise Unreadable(f"timeline[{r}][{n}] is not [tick, state]")
                got.append((e[0], self.state(e[1:], self.models[r], f"timeline[{r}][{n}]")))
            if got != self.expected_timeline[r]:
                first = next((n for n, (a, b) in enumerate(zip(got, self.expected_timeline[r]))
                              if a != b), min(len(got), len(self.expected_timeline[r])))
                self.fail(f"timeline[{r}] is not robot {r}'s trajectory on the "
                          f"{self.schedule()} schedule (from its entry {first} on)")

    def check_held_cells(self):
        """The collision rule in time: a move holds both its cells for all its ticks."""
        held = [self.held_cells(r) for r in range(len(self.traj))]
        for tick in range(self.makespan):
            holder = {}
            for r, cells in enumerate(held):
                for c in cells[tick]:
                    if c in holder:
                        self.fail(f"tick {tick}: robots {holder[c]} and {r} both hold "
                                  f"cell {list(c)}")
                    holder[c] = r

    def held_cells(self, r):
        """Per tick of the makespan, the cells robot r holds."""
        cell = self.starts[r][:2]
        out = []
        moves = iter(self.moves[r])
        move = next(moves, None)
        for tick in range(self.makespan):
            while move is not None and move[1] <= tick:
                cell = move[3][:2]
                move = next(moves, None)
            if move is not None and move[0] <= tick:
                out.append({move[2][:2], move[3][:2]})
            else:
                out.append({cell})
        return out

    # --- the metrics -----------------------------------------------------

    def reachable_free_cells(self, covered):
        """The cells the spec's reachable_free_cells counts, as a set."""
        def flood(seeds, wall):
            seen = {c for c in seeds if self.is_free(*c) and c not in wall}
            queue = deque(seen)
            while queue:
                x, y = queue.popleft()
                for dx, dy in STEP.values():
                    n = (x + dx, y + dy)
                    if n not in seen and n not in wall and self.is_free(*n):
                        seen.add(n)
                        queue.append(n)
            return seen

        failed = self.failed_at_end
        working = [r for r in range(len(self.traj)) if r not in failed]
        if not failed or not working:
            return flood([s[:2] for s in self.starts], set())
        wall = {self.traj[r][-1][:2] for r in failed}
        return covered | flood([self.traj[r][-1][:2] for r in working], wall)

    def check_metrics(self):
        rec = self.rec
        m = self.field(rec, "metrics", "record")
        robots = len(self.traj)

        def same(key, value, exact=True):
            got = m.get(key)
            ok = got == value if exact else (
                isinstance(got, (int, float)) and not isinstance(got, bool)
                and abs(got - value) <= 1e-9 * max(1.0, abs(value)))
            if not ok or (type(value) is int and not is_int(got)):
                self.fail(f"metrics.{key} is {got!r}, the record implies {value!r}")

        same("iterations", len(self.lengths))
        same("total_horizon_length", self.total)
        path = sum(p != "wait" for prims in self.prims for p in prims)
        same("total_path_length", path)
        same("avg_path_length", path / robots if robots else 0.0, exact=False)
        horizon_time = sum(h.get("planning_time_s", 0) for h in rec["horizons"])
        if not is_time(m.get("planning_time_s")) or m["planning_time_s"] < horizon_time - 1e-6:
            self.fail("metrics.planning_time_s is less than its horizons' planning times")
        covered = set()
        counts = []
        for k in range(len(self.lengths) + 1):
            last = self.first_step[k] if k < len(self.lengths) else self.total
            first = 0 if k == 0 else self.first_step[k - 1] + 1
            for t in self.traj:
                covered.update(s[:2] for s in t[first:last + 1])
            counts.append(len(covered))
        for k, h in enumerate(rec["horizons"]):
            if h.get("covered_cells") != counts[k + 1]:
                self.fail(f"horizons[{k}].covered_cells is {h.get('covered_cells')!r}, the "
                          f"trajectories cover {counts[k + 1]}")
        same("covered_cells", len(covered))
        reachable = self.reachable_free_cells(covered)
        same("reachable_free_cells", len(reachable))
        same("coverage_ratio", len(covered & reachable) / len(reachable) if reachable else 0.0,
             exact=False)
        same("complete", reachable <= covered)
        if "behaviour" in m:
            self.check_behaviour(m["behaviour"], counts)
        if self.team_record:
            busy = sum(end - begin for moves in self.moves for begin, end, pre, post in moves
                       if pre != post)
            span = self.makespan
            same("makespan_ticks", span)
            same("robot_idle_share", 1.0 - busy / (robots * span) if span and robots else 0.0,
                 exact=False)
            latency = rec["team"]["plan_latency_ticks"]
            same("planner_busy_share", latency * len(self.lengths) / span if span else 0.0,
                 exact=False)

    def check_behaviour(self, b, counts):
        robots, total = len(self.traj), self.total
        kinds = {"wait": 0, "rotate": 0, "forward": 0}
        onto_covered = 0
        covered_before = {s[:2] for s in self.starts}
        for j in range(total):
            for r, t in enumerate(self.traj):
                p = self.prims[r][j]
                kinds[p] += 1
                if p == "forward" and t[j + 1][:2] in covered_before:
                    onto_covered += 1
            covered_before.update(t[j + 1][:2] for t in self.traj)
        dropped = set()
        dropped_steps = 0
        for k, h in enumerate(self.rec["horizons"]):
            dropped.update(h.get("dropped", []))
            dropped_steps += len(h.get("dropped", [])) * self.lengths[k]
        all_steps = robots * total
        expected = {
            "wait_steps": kinds["wait"], "rotate_steps": kinds["rotate"],
            "forward_steps": kinds["forward"], "forward_onto_covered": onto_covered,
            "horizons_without_gain": sum(counts[k + 1] == counts[k]
                                         for k in range(len(self.lengths))),
            "dropped_robots": len(dropped), "dropped_robot_steps": dropped_steps,
        }
        for key, value in expected.items():
            if b.get(key) != value:
                self.fail(f"metrics.behaviour.{key} is {b.get(key)!r}, the record implies "
                          f"{value}")
        shares = {
            "wait_share": kinds["wait"] / all_steps if all_steps else 0.0,
            "rotate_share": kinds["rotate"] / all_steps if all_steps else 0.0,
            "forward_share": kinds["forward"] / all_steps if all_steps else 0.0,
            "forward_onto_covered_share":
                onto_covered / kinds["forward"] if kinds["forward"] else 0.0,
        }
        for key, value in shares.items():
            got = b.get(key)
            if not isinstance(got, (int, float)) or abs(got - value) > 1e-9:
                self.fail(f"metrics.behaviour.{key} is {got!r}, the record implies {value}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("record")
    parser.add_argument("--map", required=True, help="the true map, a MovingAI .map file")
    parser.add_argument("--quiet", action="store_true", help="print only the verdict")
    args = parser.parse_args(argv)
    try:
        problems = Referee(read_record(args.record), read_movingai(args.map)).run()
    except Unreadable as e:
        print(f"check_team_run: cannot check: {e}", file=sys.stderr)
        return 2
    if not args.quiet:
        for p in problems:
            print(p)
    verdict = "correct" if not problems else f"{len(problems)} problem(s)"
    print(f"check_team_run: {args.record}: {verdict}")
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
