"""Whole missions: the CLI's parameters, and records that are correct."""

import json
import threading
import time

import numpy as np
import pytest

import rhocop
from conftest import assert_trajectories_are_a_plan


def test_a_mission_covers_every_reachable_cell_with_a_correct_record(room):
    record = rhocop.run_mission(room, robots=4, seed=1)
    metrics = record.metrics
    assert record.complete and metrics["complete"]
    assert metrics["covered_cells"] == metrics["reachable_free_cells"] == room.free_cells
    assert metrics["coverage_ratio"] == 1.0
    assert record.validate(room) == []
    assert rhocop.validate_record(record.to_json(), room) == []
    # No worse than four times the floor (F - R) / R: a loose bound that a
    # planner gone wrong breaks.
    floor = (room.free_cells - 4) / 4
    assert metrics["total_horizon_length"] <= 4 * floor


def test_metrics_have_the_records_keys(small):
    record = rhocop.run_mission(small, robots=2, seed=3)
    document = json.loads(record.to_json())
    assert document["format"] == "rhocop-run/1"
    assert record.metrics == document["metrics"]
    assert record.as_dict() == document
    assert {"total_horizon_length", "planning_time_s", "behaviour"} <= set(record.metrics)


def test_trajectories_and_coverage_as_arrays(small):
    record = rhocop.run_mission(small, robots=3, seed=2)
    trajectories = record.trajectories
    steps = record.metrics["total_horizon_length"] + 1
    assert trajectories.shape == (3, steps, 3)
    assert trajectories.dtype == np.int32
    plan = [[(int(x), int(y), "NESW"[h]) for x, y, h in robot] for robot in trajectories]
    assert_trajectories_are_a_plan(small, plan)
    coverage = record.coverage
    assert len(coverage) == record.horizons
    assert np.all(np.diff(coverage) >= 0)
    assert coverage[-1] == small.free_cells


def test_given_starts_are_kept(small):
    starts = [(0, 0, "E"), (9, 7, "N")]
    record = rhocop.run_mission(small, starts=starts, seed=1)
    assert record.starts == starts
    assert record.complete


def test_the_same_inputs_give_the_same_mission_whatever_the_thread_count(room):
    one = rhocop.run_mission(room, robots=6, seed=4, threads=1)
    two = rhocop.run_mission(room, robots=6, seed=4, threads=2)
    assert np.array_equal(one.trajectories, two.trajectories)


def test_a_config_dict_and_a_config_file_agree(tmp_path, small):
    config = {"lmin": 2, "rho_cluster": 4, "guidance": "frontier"}
    path = tmp_path / "mission.yaml"
    path.write_text("lmin: 2\nrho_cluster: 4\nguidance: frontier\n")
    from_dict = rhocop.run_mission(small, robots=2, seed=5, config=config)
    from_file = rhocop.run_mission(small, robots=2, seed=5, config=str(path))
    assert np.array_equal(from_dict.trajectories, from_file.trajectories)
    assert from_dict.as_dict()["config"]["lmin"] == 2


def test_modes_motion_preset_sensor_and_failures_reach_the_record(small):
    record = rhocop.run_mission(small, robots=3, seed=1, mode="ideal", motion="grid",
                                preset="paper", sensor_range=2, fov=360,
                                failures=[(1, 2)])
    document = record.as_dict()
    assert document["mode"] == "ideal"
    assert document["motion_model"] == "grid"
    assert document["config"]["failures"] == [{"robot": 1, "horizon": 2}]
    assert document["config"]["sensor"] == {"range": 2, "fov_deg": 360.0}
    assert document["config"]["lmin"] == 2  # Table VII
    assert record.validate(small) == []
    faces = rhocop.run_mission(small, robots=2, seed=1, fov=60, sight_obstacles="face")
    assert faces.as_dict()["config"]["sensor"]["obstacles"] == "face"
    assert faces.validate(small) == []


@pytest.mark.parametrize("arguments, error, message", [
    ({"robots": 0}, rhocop.Error, "0 robots"),
    ({"starts": [(4, 2)]}, rhocop.Error, "obstacle"),
    ({"starts": [(1, 1, "Q")]}, rhocop.Error, "heading"),
    ({"starts": [(1, 1)], "robots": 1}, rhocop.Error, "not both"),
    ({"robots": 2, "mode": "greedy"}, rhocop.Error, "unknown mode"),
    ({"robots": 2, "motion": "drone"}, rhocop.Error, "unknown motion model"),
    ({"robots": 2, "preset": "fast"}, rhocop.Error, "unknown preset"),
    ({"robots": 2, "config": {"lmin": 0}}, rhocop.ParseError, "L_min"),
    ({"robots": 2, "config": {"no_such_key": 1}}, rhocop.ParseError, "no_such_key"),
    ({"robots": 2, "config": "/absent.yaml"}, rhocop.FileError, "absent.yaml"),
    ({"robots": 2, "failures": [(7, 1)]}, rhocop.Error, "7"),
    ({"robots": 2, "sight_obstacles": "edges"}, rhocop.Error, "centre or face"),
])
def test_bad_parameters_raise_rhocops_errors(small, arguments, error, message):
    with pytest.raises(error, match=message):
        rhocop.run_mission(small, seed=1, **arguments)


def test_progress_is_reported_after_every_horizon(small):
    seen = []
    record = rhocop.run_mission(small, robots=2, seed=1, on_horizon=seen.append)
    assert [p["horizon"] for p in seen] == list(range(1, record.horizons + 1))
    assert seen[-1]["covered"] == small.free_cells


def test_an_exception_in_the_callback_stops_the_mission_and_is_raised(small):
    def stop_at_three(progress):
        if progress["horizon"] == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        rhocop.run_mission(small, robots=2, seed=1, on_horizon=stop_at_three)


def test_other_python_threads_run_while_a_mission_plans(room):
    # A thread that notes the time every millisecond: with the GIL held
    # through the mission it could note nothing between the mission's start
    # and end; released, it keeps noting. (No progress callback here:
    # running Python in one would hand the thread the GIL.)
    stamps = []
    done = threading.Event()

    def note():
        while not done.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=note)
    thread.start()
    try:
        start = time.monotonic()
        rhocop.run_mission(room, robots=8, seed=2, threads=1)
        end = time.monotonic()
    finally:
        done.set()
        thread.join()
    assert sum(start < t < end for t in stamps) >= 5


def test_a_team_file_runs_in_ticks_with_a_correct_run2_record(room, tmp_path):
    team = tmp_path / "team.yaml"
    team.write_text(
        "types:\n"
        "  fast: {motion: turtlebot}\n"
        "  slow: {motion: turtlebot, durations: {forward: 2}, sensor: {range: 3, fov_deg: 90}}\n"
        "robots:\n"
        "  - {x: 1, y: 1, heading: E, type: fast}\n"
        "  - {x: 2, y: 1, heading: E, type: slow}\n"
        "  - {x: 1, y: 2, heading: S, type: slow}\n"
    )
    record = rhocop.run_mission(room, team=team, plan_latency=1)
    document = record.as_dict()
    assert record.complete
    assert document["format"] == "rhocop-run/2"
    assert [r["type"] for r in document["robots"]] == ["fast", "slow", "slow"]
    metrics = record.metrics
    assert metrics["makespan_ticks"] > metrics["total_horizon_length"] + metrics["iterations"]
    assert 0 < metrics["robot_idle_share"] < 1
    assert record.validate(room) == []
    with pytest.raises(rhocop.Error, match="give no robots or starts"):
        rhocop.run_mission(room, team=team, robots=3)
    on_demand = rhocop.run_mission(room, team=team, plan_latency=1, schedule="async")
    assert on_demand.complete
    assert on_demand.as_dict()["team"]["schedule"] == "async"
    assert on_demand.validate(room) == []
    broken = rhocop.run_mission(room, team=team, plan_latency=1, schedule="async",
                                failures=[(2, 1)])
    assert broken.complete
    assert broken.as_dict()["config"]["failures"] == [{"robot": 2, "horizon": 1}]
    assert any(2 in h.get("failed", []) for h in broken.as_dict()["horizons"])
    assert broken.validate(room) == []
    # Without a team file a schedule or a latency runs the placed robots
    # as a team of one type, with the mission's sensor.
    for kwargs in ({"schedule": "async"}, {"plan_latency": 2}):
        one_type = rhocop.run_mission(room, robots=2, sensor_range=2, fov=60, **kwargs)
        assert one_type.complete
        doc = one_type.as_dict()
        assert doc["format"] == "rhocop-run/2"
        assert [t["sensor"]["range"] for t in doc["team"]["types"]] == [2]
        assert one_type.validate(room) == []
    with pytest.raises(rhocop.Error, match="is not sync or async"):
        rhocop.run_mission(room, team=team, schedule="later")
