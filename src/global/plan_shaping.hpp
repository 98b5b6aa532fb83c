#pragma once
/// @file
/// What the global planner does to solved plans before it hands them out:
/// turtlebots that would stand turned toward their path, idle steps moved
/// to the end of a cluster's plan or cut from the end of a horizon, and a
/// plan request's plans ended robot by robot.
#include <optional>
#include <span>
#include <vector>

#include "rhocop/core/types.hpp"
#include "rhocop/global/global_planner.hpp"

namespace rhocop {

/// A turtlebot whose guidance path starts behind or beside it can find no
/// plan that pays within a short horizon, since turning earns nothing: an
/// active robot the plan leaves in its cell turns toward its path instead.
/// Turning in place holds only its own cell, so the plan stays safe. A plan
/// in ticks (`durations`, per robot, or empty for one tick a primitive)
/// holds each turn for the robot's rotation ticks.
void turn_idle_toward_paths(HorizonPlan& plan, const std::vector<std::optional<Cell>>& first_step,
                            std::span<const MotionModelKind> motions,
                            std::span<const PrimitiveDurations> durations);

/// A step in which every one of `trajectories` (a cluster's active
/// robots, of one length) keeps its state is dropped, the last state held
/// one step longer: the robots pass through the same states in the same
/// order, so no two share or swap cells that did not before.
void compact_idle_steps(std::vector<Trajectory>& trajectories);

/// The trajectories of `robots` in `plan`, in that order.
std::vector<Trajectory> trajectories_of(const HorizonPlan& plan, std::span<const int> robots);

/// Writes `trajectories` back as those of `robots` in `plan`.
void put_trajectories(HorizonPlan& plan, std::span<const int> robots,
                      std::vector<Trajectory> trajectories);

/// Every cluster's idle steps moved to the end of its plan
/// (compact_idle_steps); dormant robots stand still anyway.
void move_idle_steps_to_end(HorizonPlan& plan);

/// Steps at the end of a horizon in which no robot does anything only delay
/// the next plan: the horizon ends after the last step that changes some
/// robot's state (a plan with no such step keeps its length, so that the
/// stall rule can see it).
void trim_idle_tail(HorizonPlan& plan);

/// A plan request's plans end robot by robot: each asking robot's after
/// its last change of state, the others' plans emptied. A robot that only
/// waits keeps one tick and asks again at once: the others move on, and
/// whatever held it back may be gone (waiting out whole horizons left
/// robots idle a sixth of the time). Cutting a robot's trailing waits
/// leaves it parked where it already stood, which its cluster's plan kept
/// clear of anyway.
void end_plans_robot_by_robot(HorizonPlan& plan, const PlanRequest& request, bool trim);

}  // namespace rhocop
