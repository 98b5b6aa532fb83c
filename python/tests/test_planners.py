"""Cluster problems, and planners written in Python used in missions."""

import threading

import numpy as np
import pytest

import rhocop


class Counting(rhocop.CoveragePlanner):
    """bnb underneath, counting the problems it is given."""

    solves = 0
    lock = threading.Lock()

    def solve(self, problem, limits):
        with Counting.lock:
            Counting.solves += 1
        assert not limits.expired()
        return rhocop.solve(problem, "bnb", budget=limits.resource_limit)


class Waits(rhocop.CoveragePlanner):
    """The all-wait plan, returned as a PlanResult."""

    def solve(self, problem, limits):
        return rhocop.PlanResult(problem.all_wait_plan(), status="feasible")


class Cheats(rhocop.CoveragePlanner):
    """Teleports every robot to the box's corner: a plan to refuse."""

    def solve(self, problem, limits):
        x0, y0, _, _ = problem.box
        return [[s] + [(x0, y0, "N")] * problem.horizon for s in problem.starts]


class Raises(rhocop.CoveragePlanner):
    def solve(self, problem, limits):
        raise ValueError("no plan for you")


def test_a_problem_file_is_solved_optimally_by_both_planners(problems):
    problem = rhocop.ClusterProblem.load(problems / "two-turtlebots.json")
    bnb = rhocop.solve(problem, "bnb")
    z3 = rhocop.solve(problem, "z3")
    assert bnb.status == z3.status == "optimal"
    assert bnb.objective == pytest.approx(z3.objective)
    assert problem.check_plan(bnb.plan) == []
    assert problem.objective(bnb.plan) == pytest.approx(bnb.objective)
    x0, y0, x1, y1 = problem.box
    assert problem.utility.shape == problem.allowed.shape == (y1 - y0 + 1, x1 - x0 + 1)
    again = rhocop.ClusterProblem.from_json(problem.to_json())
    assert rhocop.solve(again).objective == pytest.approx(bnb.objective)


def test_a_python_planner_solves_a_problem_and_its_plan_is_checked(problems):
    problem = rhocop.ClusterProblem.load(problems / "two-turtlebots.json")
    assert rhocop.solve(problem, Counting()).status == "optimal"
    waits = rhocop.solve(problem, Waits())
    assert waits.status == "feasible" and waits.plan == problem.all_wait_plan()
    cheat = rhocop.solve(problem, Cheats())
    assert cheat.status == "error" and "invalid plan" in cheat.message and not cheat
    assert problem.check_plan(Cheats().solve(problem, None)) != []
    with pytest.raises(rhocop.Error, match="objective of an invalid plan"):
        problem.objective(Cheats().solve(problem, None))


def test_a_registered_python_planner_plans_a_whole_mission(small):
    rhocop.register_planner("test-counting", Counting)
    assert "test-counting" in rhocop.planner_names()
    Counting.solves = 0
    mine = rhocop.run_mission(small, robots=3, seed=2, config={"planner": "test-counting"})
    ours = rhocop.run_mission(small, robots=3, seed=2)
    assert Counting.solves >= mine.horizons
    assert mine.validate(small) == []
    assert mine.as_dict()["config"]["planner"] == "test-counting"
    assert np.array_equal(mine.trajectories, ours.trajectories)


def test_registering_a_python_name_again_replaces_its_factory(small):
    rhocop.register_planner("test-replaced", Raises)
    rhocop.register_planner("test-replaced", Waits)
    record = rhocop.run_mission(small, robots=2, seed=1, max_horizons=3,
                                config={"planner": "test-replaced"})
    assert not record.complete and record.coverage[-1] == 2
    with pytest.raises(rhocop.Error, match="taken|already"):
        rhocop.register_planner("bnb", Waits)
    with pytest.raises(rhocop.Error, match="callable"):
        rhocop.register_planner("test-not-callable", 3)


def test_a_mission_never_executes_an_invalid_python_plan(small):
    rhocop.register_planner("test-cheats", Cheats)
    record = rhocop.run_mission(small, robots=2, seed=1, max_horizons=4,
                                config={"planner": "test-cheats"})
    assert record.validate(small) == []
    assert not record.complete


def test_a_python_planners_exception_is_raised_with_its_message(small):
    rhocop.register_planner("test-raises", Raises)
    with pytest.raises(rhocop.Error, match='"test-raises": ValueError: no plan for you'):
        rhocop.run_mission(small, robots=2, seed=1, config={"planner": "test-raises"})


def test_a_plan_result_names_a_known_status():
    with pytest.raises(rhocop.Error, match="unknown plan status"):
        rhocop.PlanResult([], status="great")
