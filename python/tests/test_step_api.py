"""The step API: a simulator written in Python drives the global planner."""

import numpy as np
import pytest

import rhocop
from conftest import assert_trajectories_are_a_plan


def simulate(workspace, starts, planner, max_horizons=500, motions=None):
    """The loop a Python simulator runs: sense, merge, plan, execute; robot
    i senses with the range finder of motions[i] (all turtlebots unless given)."""
    motions = motions or ["turtlebot"] * len(starts)
    view = rhocop.GlobalView(workspace.width, workspace.height)
    view.merge([rhocop.sense(workspace, [s], m) for s, m in zip(starts, motions)])
    states, newly, horizons = list(starts), 0, 0
    for horizons in range(1, max_horizons + 1):
        plan = planner.plan(view, states, newly)
        if not plan.work_left:
            break
        assert_trajectories_are_a_plan(workspace, plan.trajectories)
        assert all(len(t) == plan.length + 1 for t in plan.trajectories)
        assert [t[0] for t in plan.trajectories] == states
        before = view.count("covered")
        view.merge([rhocop.sense(workspace, t, m) for t, m in zip(plan.trajectories, motions)])
        newly = view.count("covered") - before
        states = [t[-1] for t in plan.trajectories]
    return view, horizons


def test_a_python_loop_covers_the_workspace(room):
    starts = [(1, 1, "S"), (30, 1, "S"), (1, 30, "N"), (30, 30, "N")]
    view, horizons = simulate(room, starts, rhocop.GlobalPlanner(seed=1))
    assert view.count("covered") == room.free_cells
    assert horizons < 500


def test_the_views_arrays_follow_the_workspaces_convention(small):
    view = rhocop.GlobalView(small.width, small.height)
    assert (view.knowledge() == -1).all() and (view.status() == 0).all()
    view.merge(rhocop.sense(small, [(3, 3, "E")]))
    knowledge = view.knowledge()
    assert knowledge[3, 4] == 1  # the wall east of the robot
    assert knowledge[3, 3] == 0 and view.status()[3, 3] == 2
    assert view.count("covered") == 1
    full = rhocop.GlobalView.fully_observed(small)
    assert (full.knowledge() == small.to_numpy()).all()


def test_a_sensor_sighting_faces_sees_a_wall_along_its_view():
    corridor = rhocop.Workspace.from_rows([".@.", ".@.", ".@.", ".@.", "..."])
    by = {s: rhocop.GlobalView(3, 5) for s in ("centre", "face")}
    for sighting, view in by.items():
        view.merge(rhocop.sense(corridor, [(2, 4, "N")], fov=45, sensor_range=4,
                                sight_obstacles=sighting))
    assert by["centre"].knowledge()[1, 1] == -1  # hidden behind (1, 2)
    assert by["face"].knowledge()[1, 1] == 1
    with pytest.raises(rhocop.Error, match="centre or face"):
        rhocop.sense(corridor, [(2, 4, "N")], sight_obstacles="edge")


def test_a_grid_robot_senses_all_round_or_is_refused(small):
    all_round = rhocop.sense(small, [(3, 3, "N")], "grid")
    assert all_round.width == small.width
    with pytest.raises(rhocop.Error, match="no heading to face"):
        rhocop.sense(small, [(3, 3, "N")], "grid", fov=90)


def test_a_local_view_by_hand_merges_as_a_sensed_one(small):
    view = rhocop.GlobalView(small.width, small.height)
    local = rhocop.LocalView(small.width, small.height)
    local.mark_covered(0, 0)
    local.record(1, 0, 0.0)
    local.record(4, 2, 1.0)
    view.merge(local)
    assert view.count("covered") == 1 and view.count("visible") == 2
    with pytest.raises(rhocop.Error, match="outside"):
        local.mark_covered(10, 0)
    with pytest.raises(rhocop.Error, match="probability"):
        local.record(1, 1, 1.5)


def test_a_horizon_plan_describes_its_clusters(small):
    view = rhocop.GlobalView.fully_observed(small)
    plan = rhocop.GlobalPlanner(config={"guidance": "frontier"}).plan(
        view, [(0, 0, "S"), (9, 7, "N")])
    robots = sorted(r for c in plan.clusters for r in c["robots"])
    assert robots == [0, 1]
    for cluster in plan.clusters:
        x0, y0, x1, y1 = cluster["box"]
        assert x0 <= x1 and y0 <= y1
        assert cluster["status"] in ("optimal", "feasible")
    assert plan.work_left and plan.reachable_work > 0
    assert plan.dropped == [] and plan.failed == []


def test_bad_states_raise_rhocops_errors(small):
    view = rhocop.GlobalView.fully_observed(small)
    planner = rhocop.GlobalPlanner()
    with pytest.raises(rhocop.Error, match="outside"):
        planner.plan(view, [(40, 40, "S")])
    with pytest.raises(rhocop.Error, match="robot"):
        planner.plan(view, [(1, 1, "S"), (1, 1, "N")])
    with pytest.raises(rhocop.Error, match="expected"):
        planner.plan(view, [(1,)])
    with pytest.raises(rhocop.Error, match="free"):
        rhocop.sense(small, [(4, 2, "S")])


def test_a_time_limit_cuts_the_solves_short_and_the_plan_stays_whole(small):
    view = rhocop.GlobalView.fully_observed(small)
    starts = [(0, 0, "S"), (9, 7, "N"), (0, 7, "E")]
    plan = rhocop.GlobalPlanner().plan(view, starts, time_limit=0.0)
    assert [t[0] for t in plan.trajectories] == starts
    assert 0 <= plan.fallbacks <= len(plan.clusters)
    assert_trajectories_are_a_plan(small, plan.trajectories)


def test_a_restored_planner_plans_what_the_saved_one_would(room):
    starts = [(1, 1, "S"), (30, 1, "S"), (1, 30, "N")]
    view = rhocop.GlobalView(room.width, room.height)
    view.merge([rhocop.sense(room, [s]) for s in starts])
    first = rhocop.GlobalPlanner(seed=3, threads=1)
    states, newly = list(starts), 0
    for _ in range(5):
        plan = first.plan(view, states, newly)
        before = view.count("covered")
        view.merge([rhocop.sense(room, t) for t in plan.trajectories])
        newly = view.count("covered") - before
        states = [t[-1] for t in plan.trajectories]
    restored = rhocop.GlobalPlanner(seed=8, threads=2)
    restored.restore_state(first.save_state())
    assert restored.plan(view, states, newly).trajectories == first.plan(view, states, newly).trajectories
    with pytest.raises(rhocop.Error, match="restore the planner's state"):
        restored.restore_state("{}")


def test_a_belief_revises_the_view_when_a_person_walks_off():
    data = np.zeros(6 * 4, dtype=np.int8)
    world = rhocop.Workspace.from_occupancy_grid(data, 6, 4, 0.5)
    view = rhocop.GlobalView(6, 4)
    local = rhocop.LocalView(6, 4)
    local.mark_covered(2, 1)
    view.merge(local)
    belief = rhocop.OccupancyBelief(6, 4)
    belief.fuse(2, 1, 0.95)  # a person stands where a robot has been
    view.revise(belief)
    assert view.knowledge()[1, 2] == 1 and view.status()[1, 2] == 2
    # A scan along the row from (0, 1)'s centre, with no return: misses only.
    x, y = world.cell_center(0, 1)
    for _ in range(6):
        assert belief.fuse_scan(world, (x, y), 0.0, 0.0, 0.1, [float("inf")], range_max=2.0) >= 4
    view.revise(belief)
    assert view.knowledge()[1, 2] == 0 and view.status()[1, 2] == 2
    assert belief.knowledge()[1, 3] == 0 and belief.knowledge()[0, 0] == -1
    with pytest.raises(rhocop.Error, match="occupancy"):
        view.revise_cell(0, 0, "maybe")
    with pytest.raises(rhocop.Error, match="Pr\\(OBS\\)"):
        belief.fuse(0, 0, 2.0)


def test_a_team_file_plans_turtlebots_and_grid_robots_together(room, tmp_path):
    team = tmp_path / "mixed.yaml"
    team.write_text(
        "types:\n"
        "  tb: {motion: turtlebot}\n"
        "  rover: {motion: grid, costs: {move: 0.1, rotate: 0.1, wait: 0.0}}\n"
        "robots:\n"
        "  - {x: 1, y: 1, heading: S, type: tb}\n"
        "  - {x: 30, y: 1, type: rover}\n"
        "  - {x: 1, y: 30, heading: N, type: tb}\n"
        "  - {x: 30, y: 30, type: rover}\n"
    )
    starts = [(1, 1, "S"), (30, 1, "N"), (1, 30, "N"), (30, 30, "N")]
    planner = rhocop.GlobalPlanner(team=str(team), seed=1)
    motions = ["turtlebot", "grid", "turtlebot", "grid"]
    view, horizons = simulate(room, starts, planner, motions=motions)
    assert view.count("covered") == room.free_cells
    assert horizons < 500
    with pytest.raises(rhocop.Error, match="not both"):
        rhocop.GlobalPlanner(motion="grid", team=str(team))


def test_a_request_plans_only_the_robots_that_asked_around_the_others(small):
    view = rhocop.GlobalView.fully_observed(small)
    states = [(0, 0, "E"), (9, 7, "N")]
    planner = rhocop.GlobalPlanner()
    held = [[(9, 7)], [(9, 7), (9, 6)], [(9, 6)]]
    plan = planner.plan_requested(view, states, asking=[0], held=held)
    first, other = plan.trajectories
    assert other == [] and first[0] == states[0]
    assert len(first) >= 2
    for tick in range(1, len(first)):
        cells = {first[tick - 1][:2], first[tick][:2]}
        assert not cells & set(held[min(tick, len(held)) - 1])
    with pytest.raises(rhocop.Error, match="where robot 0 starts"):
        planner.plan_requested(view, states, asking=[0], held=[[(0, 0)]])
    # A planner that takes 6 ticks to answer asks for plans that long.
    longer = planner.plan_requested(view, states, asking=[0], held=held, min_steps=6)
    assert longer.length >= 6 and len(longer.trajectories[0]) == longer.length + 1
    with pytest.raises(rhocop.Error, match="min_steps is -1"):
        planner.plan_requested(view, states, asking=[0], min_steps=-1)
