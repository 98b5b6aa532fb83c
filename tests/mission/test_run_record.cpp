#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "rhocop/mission/run_record.hpp"
#include "rhocop/workspace/default_workspace.hpp"

namespace rhocop {
namespace {

using nlohmann::json;

class RunRecordValidation : public testing::Test {
 protected:
  void SetUp() override {
    MissionParams params;
    params.seed = 3;
    record_ = run_mission(truth_, "<default>", place_robots(truth_, 3, 3), params);
    ASSERT_TRUE(record_.metrics.complete);
    doc_ = json::parse(run_record_to_json(record_));
  }

  /// The problems the validator finds after `mutate` changes the record.
  std::vector<std::string> after(const std::function<void(json&)>& mutate) const {
    json changed = doc_;
    mutate(changed);
    return validate_run_record(changed.dump(), truth_);
  }

  void expect_flagged(const std::function<void(json&)>& mutate, const std::string& says) const {
    EXPECT_THAT(after(mutate), testing::Contains(testing::HasSubstr(says)));
  }

  /// A step t at which robot r moves.
  [[nodiscard]] std::size_t moving_step(std::size_t r) const {
    const json& tr = doc_["trajectories"][r];
    for (std::size_t t = 1; t < tr.size(); ++t) {
      if (tr[t][0] != tr[t - 1][0] || tr[t][1] != tr[t - 1][1]) {
        return t;
      }
    }
    return 0;
  }

  const WorkspaceGrid truth_ = default_workspace();
  MissionRecord record_;
  json doc_;
};

TEST_F(RunRecordValidation, AcceptsTheMissionsOwnRecord) {
  const auto problems = validate_run_record(doc_.dump(), truth_);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST_F(RunRecordValidation, FlagsATeleport) {
  expect_flagged(
      [](json& d) {
        d["trajectories"][0][3] = d["trajectories"][0][3 + 0];
        d["trajectories"][0][3][0] = d["trajectories"][0][3][0].get<int>() + 2;
      },
      "is no primitive");
}

TEST_F(RunRecordValidation, FlagsTurnsAndMovesThatAreNoTurtlebotPrimitive) {
  const json start = doc_["trajectories"][0][0];
  const int x = start[0].get<int>();
  const int y = start[1].get<int>();
  const std::string h = start[2].get<std::string>();
  const std::map<std::string, std::pair<std::string, std::array<int, 2>>> turned{
      {"N", {"S", {1, 0}}}, {"S", {"N", {1, 0}}}, {"E", {"W", {0, 1}}}, {"W", {"E", {0, 1}}}};
  const auto& [opposite, side] = turned.at(h);
  for (const json& second : {json::array({x, y, opposite}),               // a U-turn in place
                             json::array({x + side[0], y + side[1], h}),  // a step sideways
                             json::array({x + side[0], y + side[1], opposite})}) {
    expect_flagged([&](json& d) { d["trajectories"][0][1] = second; }, "robot 0 t=0->1:");
  }
}

TEST(RunRecordGrid, FlagsADiagonalStep) {
  const WorkspaceGrid truth = default_workspace();
  MissionParams params;
  params.motion = MotionModelKind::grid;
  const MissionRecord record = run_mission(truth, "<default>", place_robots(truth, 2, 5), params);
  json doc = json::parse(run_record_to_json(record));
  ASSERT_TRUE(validate_run_record(doc.dump(), truth).empty());
  json& tr = doc["trajectories"][0];
  tr[1] = json::array({tr[0][0].get<int>() + 1, tr[0][1].get<int>() + 1});
  EXPECT_THAT(validate_run_record(doc.dump(), truth),
              testing::Contains(testing::HasSubstr("robot 0 t=0->1:")));
}

TEST_F(RunRecordValidation, FlagsAStateOnAnObstacle) {
  expect_flagged(
      [](json& d) {
        d["trajectories"][1][2] = json::array({0, 0, "N"});
      },
      "not a free cell of the true map");
}

TEST_F(RunRecordValidation, FlagsTwoRobotsOnOneCell) {
  expect_flagged(
      [](json& d) {
        for (std::size_t t = 0; t < d["trajectories"][1].size(); ++t) {
          d["trajectories"][1][t] = d["trajectories"][0][t];
        }
      },
      "both occupy or sweep");
}

TEST_F(RunRecordValidation, NamesACellThatARobotTurnsOrWaitsOnOnce) {
  // Robot 1 stays on robot 0's start for the first step, while robot 0
  // stays or turns there: the one cell both hold is named once.
  const std::vector<std::string> problems = after([](json& d) {
    d["trajectories"][1][0] = d["trajectories"][0][0];
    d["trajectories"][1][1] = d["trajectories"][0][0];
  });
  const std::string first_step = "t=0->1: robots 0 and 1 both occupy or sweep";
  const auto named = std::count_if(problems.begin(), problems.end(),
                                   [&](const std::string& p) { return p.starts_with(first_step); });
  const json& start = doc_["trajectories"][0][0];
  const json& next = doc_["trajectories"][0][1];
  ASSERT_TRUE(start[0] == next[0] && start[1] == next[1]) << "robot 0 must stay on its cell";
  EXPECT_EQ(named, 1) << testing::PrintToString(problems);
}

TEST_F(RunRecordValidation, FlagsWrongMetrics) {
  expect_flagged(
      [](json& d) { d["metrics"]["iterations"] = d["metrics"]["iterations"].get<int>() + 1; },
      "metrics.iterations");
  expect_flagged([](json& d) { d["metrics"]["complete"] = false; }, "metrics.complete");
  expect_flagged([](json& d) { d["metrics"]["avg_path_length"] = 1.5; }, "metrics.avg_path_length");
  expect_flagged([](json& d) { d["metrics"]["planning_time_s"] = -1.0; },
                 "metrics.planning_time_s");
  expect_flagged([](json& d) { d["horizons"][0]["covered_cells"] = 1; }, "covered_cells");
}

TEST_F(RunRecordValidation, BehaviourAccountsForEveryRobotStep) {
  const MissionBehaviour& b = record_.metrics.behaviour;
  EXPECT_EQ(b.robot_steps(), record_.metrics.total_horizon_length *
                                 static_cast<std::int64_t>(record_.trajectories.size()));
  EXPECT_EQ(b.rotate_steps + b.forward_steps, record_.metrics.total_path_length);
  // every newly covered cell took a forward step that was not onto a covered cell
  EXPECT_EQ(b.forward_steps - b.forward_onto_covered,
            record_.metrics.covered_cells - static_cast<std::int64_t>(record_.trajectories.size()));
  EXPECT_NEAR(b.share(b.wait_steps) + b.share(b.rotate_steps) + b.share(b.forward_steps), 1.0,
              1e-12);
  EXPECT_LE(b.horizons_without_gain, record_.metrics.iterations);
}

TEST_F(RunRecordValidation, FlagsWrongBehaviour) {
  for (const char* key : {"wait_steps", "rotate_steps", "forward_steps", "forward_onto_covered",
                          "horizons_without_gain", "dropped_robots", "dropped_robot_steps"}) {
    expect_flagged(
        [key](json& d) {
          json& v = d["metrics"]["behaviour"][key];
          v = v.get<std::int64_t>() + 1;
        },
        fmt::format("metrics.behaviour.{}", key));
  }
  expect_flagged([](json& d) { d["metrics"]["behaviour"]["forward_share"] = 0.5; },
                 "metrics.behaviour.forward_share");
  expect_flagged([](json& d) { d["metrics"]["behaviour"].erase("wait_share"); },
                 "metrics.behaviour.wait_share is missing");
  const auto without = after([](json& d) { d["metrics"].erase("behaviour"); });
  EXPECT_TRUE(without.empty()) << "the statistics are optional: " << without.front();
}

TEST_F(RunRecordValidation, FlagsKnowledgeThatIsWrongRepeatedOrTooFar) {
  expect_flagged(
      [](json& d) {
        json& k = d["initial_known"][0];
        k[2] = 1 - k[2].get<int>();
      },
      "truly");
  expect_flagged([](json& d) { d["initial_known"].push_back(d["initial_known"][0]); },
                 "already known");
  // A free cell that a robot enters, learnt only in the last horizon.
  expect_flagged(
      [](json& d) {
        json& horizons = d["horizons"];
        std::size_t t0 = 0;
        for (std::size_t k = 0; k + 1 < horizons.size(); ++k) {
          json& found = horizons[k]["discovered"];
          for (std::size_t i = 0; i < found.size(); ++i) {
            for (const json& tr : d["trajectories"]) {
              for (std::size_t t = t0 + 1; t < tr.size(); ++t) {
                if (found[i][2] == 0 && tr[t][0] == found[i][0] && tr[t][1] == found[i][1]) {
                  const json cell = found[i];
                  found.erase(i);
                  horizons.back()["discovered"].push_back(cell);
                  return;
                }
              }
            }
          }
          t0 += horizons[k]["length"].get<std::size_t>();
        }
      },
      "not known free before the horizon");
}

TEST_F(RunRecordValidation, FlagsMovesIntoCellsNotYetKnownFree) {
  // Forget every cell discovered during the mission: the robots then enter
  // cells nobody knew.
  expect_flagged(
      [](json& d) {
        for (json& h : d["horizons"]) {
          h["discovered"] = json::array();
        }
      },
      "not known free before the horizon");
}

TEST_F(RunRecordValidation, FlagsADormantRobotThatMoves) {
  const std::size_t t = moving_step(0);
  ASSERT_GT(t, 0U);
  expect_flagged(
      [t](json& d) {
        std::size_t t0 = 0;
        for (json& h : d["horizons"]) {
          const std::size_t end = t0 + h["length"].get<std::size_t>();
          if (t > t0 && t <= end) {
            for (json& c : h["clusters"]) {
              auto active = c["active"].get<std::vector<int>>();
              if (std::erase(active, 0) > 0) {
                c["active"] = active;
                c["dormant"].push_back(0);
              }
            }
            return;
          }
          t0 = end;
        }
      },
      "dormant, dropped or failed but moves");
}

TEST_F(RunRecordValidation, FlagsPartitionAndBoxErrors) {
  expect_flagged(
      [](json& d) { d["horizons"][0]["clusters"].push_back(d["horizons"][0]["clusters"][0]); },
      "two clusters");
  expect_flagged(
      [](json& d) {
        d["horizons"][0]["clusters"][0]["box"] = json::array({0, 0, 0, 0});
      },
      "leaves its box");
  expect_flagged([](json& d) { d["horizons"][1]["dropped"] = json::array({0}); },
                 "clustered and dropped");
}

// Every rule of the run format, planted one at a time in a correct record:
// each violation is flagged, in words that name it (docs/run-record.md).
TEST_F(RunRecordValidation, EveryRuleFlagsItsPlantedViolation) {
  const auto bump = [](json& v, int by) { v = v.get<std::int64_t>() + by; };
  struct Planted {
    const char* rule;
    std::function<void(json&)> mutate;
    const char* says;
  };
  const std::vector<Planted> planted{
      {"robot ids", [](json& d) { d["robots"][1]["id"] = 7; }, "robots[1].id is 7"},
      {"a trajectory per robot", [](json& d) { d["trajectories"].erase(2); },
       "3 robots but 2 trajectories"},
      {"trajectory length",
       [](json& d) { d["trajectories"][0].erase(d["trajectories"][0].size() - 1); }, "robot 0:"},
      {"start", [&](json& d) { d["robots"][0]["start"] = d["trajectories"][0][moving_step(0)]; },
       "robot 0: trajectory does not begin at its start"},
      {"distinct starts",
       [](json& d) {
         d["robots"][1]["start"] = d["robots"][0]["start"];
         d["trajectories"][1] = d["trajectories"][0];
       },
       "two robots start on the same cell"},
      {"horizon index", [](json& d) { d["horizons"][1]["index"] = 5; }, "horizons[1].index is 5"},
      {"fallbacks", [](json& d) { d["horizons"][0]["fallbacks"] = -1; }, "fallbacks is -1"},
      {"cluster members",
       [](json& d) { d["horizons"][0]["clusters"][0]["robots"] = json::array(); },
       "a cluster without robots"},
      {"known robots", [](json& d) { d["horizons"][0]["clusters"][0]["robots"].push_back(9); },
       "horizon 0: no robot 9"},
      {"active and dormant",
       [](json& d) { d["horizons"][0]["clusters"][0]["active"] = json::array(); },
       "horizon 0: active and dormant do not split a cluster"},
      {"every robot once",
       [](json& d) {
         json& clusters = d["horizons"][0]["clusters"];
         clusters.erase(clusters.size() - 1);
       },
       "horizon 0: clusters, dropped and failed do not hold every robot once"},
      {"disjoint boxes",
       [](json& d) {
         for (json& h : d["horizons"]) {
           if (h["clusters"].size() > 1) {
             for (json& c : h["clusters"]) {
               c["box"] = json::array({0, 0, 39, 39});
             }
             return;
           }
         }
         FAIL() << "no horizon with two clusters to plant overlapping boxes in";
       },
       "two boxes overlap"},
      {"dropped stays dropped",
       [](json& d) {
         json& h = d["horizons"][1];
         h["dropped"] = json::array({0});
         for (json& c : h["clusters"]) {
           for (const char* list : {"robots", "active", "dormant"}) {
             json kept = json::array();
             for (const json& r : c[list]) {
               if (r != 0) {
                 kept.push_back(r);
               }
             }
             c[list] = kept;
           }
         }
         json clusters = json::array();  // a cluster of robot 0 alone goes
         for (const json& c : h["clusters"]) {
           if (!c["robots"].empty()) {
             clusters.push_back(c);
           }
         }
         h["clusters"] = clusters;
       },
       "horizon 2: a dropped robot came back"},
      {"sensor range", [](json& d) { d["config"]["sensor"]["range"] = 0; },
       "config.sensor.range is 0"},
      {"obstacle sighting", [](json& d) { d["config"]["sensor"]["obstacles"] = "edges"; },
       "config.sensor.obstacles is \"edges\", not \"centre\" or \"face\""},
      {"initial knowledge on the map",
       [](json& d) {
         d["initial_known"].push_back(json::array({-1, 0, 0}));
       },
       "(-1, 0) is outside the map"},
      {"true knowledge", [](json& d) { d["initial_known"][0][2] = 1; },
       "said obstacle, truly free"},
      {"knowledge in range",
       [](json& d) {
         d["horizons"][0]["discovered"].push_back(json::array({0, 0, 1}));
       },
       "(0, 0) discovered out of every robot's sensor range"},
      {"covered per horizon", [&](json& d) { bump(d["horizons"][0]["covered_cells"], 1); },
       "horizon 0: covered_cells is"},
      {"metrics.iterations", [&](json& d) { bump(d["metrics"]["iterations"], 1); },
       "metrics.iterations"},
      {"metrics.total_horizon_length",
       [&](json& d) { bump(d["metrics"]["total_horizon_length"], -1); },
       "metrics.total_horizon_length"},
      {"metrics.total_path_length", [&](json& d) { bump(d["metrics"]["total_path_length"], 1); },
       "metrics.total_path_length"},
      {"metrics.covered_cells", [&](json& d) { bump(d["metrics"]["covered_cells"], -1); },
       "metrics.covered_cells"},
      {"metrics.reachable_free_cells",
       [&](json& d) { bump(d["metrics"]["reachable_free_cells"], 1); },
       "metrics.reachable_free_cells"},
      {"metrics.coverage_ratio", [](json& d) { d["metrics"]["coverage_ratio"] = 0.5; },
       "metrics.coverage_ratio is 0.5"},
      {"metrics.behaviour", [&](json& d) { bump(d["metrics"]["behaviour"]["wait_steps"], 1); },
       "metrics.behaviour.wait_steps"},
  };
  for (const Planted& p : planted) {
    SCOPED_TRACE(p.rule);
    expect_flagged(p.mutate, p.says);
  }
}

// A robot that broke down stays broken: its id may not reappear in a
// cluster of a later horizon.
TEST(RunRecordFailures, AFailedRobotThatComesBackIsFlagged) {
  const WorkspaceGrid truth(12, 10);
  MissionParams params;
  params.failures = {{1, 1}};
  const MissionRecord record = run_mission(truth, "open", place_robots(truth, 3, 4), params);
  json doc = json::parse(run_record_to_json(record));
  ASSERT_TRUE(validate_run_record(doc.dump(), truth).empty());
  json& horizons = doc["horizons"];
  ASSERT_GE(horizons.size(), 3U);
  json& last = horizons[horizons.size() - 1];
  ASSERT_EQ(last["failed"], json::array({1}));
  last.erase("failed");
  last["clusters"][0]["robots"].push_back(1);
  last["clusters"][0]["dormant"].push_back(1);
  EXPECT_THAT(validate_run_record(doc.dump(), truth),
              testing::Contains(testing::HasSubstr(
                  fmt::format("horizon {}: a failed robot came back", horizons.size() - 1))));
}

TEST_F(RunRecordValidation, SaysWhenItIsNoRecordAtAll) {
  EXPECT_NE(validate_run_record("{", truth_).front().find("not a strict JSON document"),
            std::string::npos);
  EXPECT_NE(validate_run_record("{\"format\": \"rhocop-run/1\"}", truth_)
                .front()
                .find("mode is null, not a string"),
            std::string::npos);
  EXPECT_FALSE(validate_run_record(doc_.dump(), WorkspaceGrid(5, 5)).empty());
}

// Rule 6: what a reader that truncated or wrapped numbers would certify.
TEST_F(RunRecordValidation, FlagsNumbersThatAreNotTheIntegersTheyMustBe) {
  expect_flagged([](json& d) { d["trajectories"][0][2][0] = 1.5; }, "robot 0 at t=2: state");
  expect_flagged([](json& d) { d["trajectories"][1][1][1] = std::int64_t{1} << 40; },
                 "robot 1 at t=1: state");
  expect_flagged([](json& d) { d["robots"][0]["id"] = 0.5; }, "robots[0].id is 0.5");
  expect_flagged([](json& d) { d["map"]["width"] = 1e300; }, "map.width");
  expect_flagged([](json& d) { d["horizons"][0]["length"] = 2.5; }, "length is 2.5");
  expect_flagged([](json& d) { d["horizons"][1]["covered_cells"] = "9"; }, "covered_cells");
  expect_flagged([](json& d) { d["initial_known"][0][2] = 0.5; }, "initial_known[0]");
  expect_flagged([](json& d) { d["initial_known"][0][2] = 2; }, "has state 2, not 0 or 1");
  expect_flagged([](json& d) { d["metrics"]["iterations"] = 3.0; }, "metrics.iterations");
  expect_flagged([](json& d) { d["metrics"]["complete"] = 1; }, "not true or false");
  expect_flagged([](json& d) { d["config"]["sensor"]["range"] = 0; }, "config.sensor.range");
}

// Lengths whose sum wraps to the trajectories' length once crashed the
// validator and `render` (issue 16).
TEST_F(RunRecordValidation, FlagsHorizonLengthsThatWrapOrAreNotPositive) {
  const auto huge = std::numeric_limits<std::int64_t>::max();
  expect_flagged(
      [huge](json& d) {
        d["horizons"][0]["length"] = huge;
        d["horizons"][1]["length"] = huge;
      },
      "not a positive integer");
  expect_flagged([](json& d) { d["horizons"][0]["length"] = -3; }, "length is -3");
}

TEST_F(RunRecordValidation, FlagsShapesTheRulesRelyOn) {
  expect_flagged([](json& d) { d["horizons"][1]["index"] = 5; }, "horizons[1].index is 5");
  expect_flagged([](json& d) { d["horizons"][0]["planning_time_s"] = -0.1; },
                 "not a finite non-negative number");
  expect_flagged([](json& d) { d["horizons"][0]["fallbacks"] = -1; }, "fallbacks is -1");
  expect_flagged(
      [](json& d) {
        json& active = d["horizons"][0]["clusters"][0]["active"];
        active.push_back(active[0]);
      },
      "active lists a robot twice");
  expect_flagged([](json& d) { d["horizons"][0]["clusters"][0]["box"].push_back(3); }, "box is");
  expect_flagged([](json& d) { d["initial_known"][0].push_back(0); }, "initial_known[0] is");
  expect_flagged([](json& d) { d["horizons"][0]["clusters"][0]["robots"] = json::array(); },
                 "a cluster without robots");
  expect_flagged([](json& d) { d["metrics"]["coverage_ratio"] = 0.5; },
                 "metrics.coverage_ratio is 0.5");
  expect_flagged([](json& d) { d["metrics"]["coverage_ratio"] = 2.0; },
                 "metrics.coverage_ratio is 2.0");
}

// The validator reads the horizons apart from the rest of the record, one
// at a time: wherever they stand in the document, each is still checked.
TEST_F(RunRecordValidation, ReadsTheHorizonsWhereverTheyStand) {
  const auto with_horizons = [&](bool first, const std::function<void(json&)>& mutate) {
    json changed = doc_;
    mutate(changed);
    nlohmann::ordered_json out;
    if (first) {
      out["horizons"] = changed["horizons"];
    }
    for (const auto& [key, value] : changed.items()) {
      if (key != "horizons") {
        out[key] = value;
      }
    }
    if (!first) {
      out["horizons"] = changed["horizons"];
    }
    return validate_run_record(out.dump(), truth_);
  };
  for (const bool first : {true, false}) {
    EXPECT_THAT(with_horizons(first, [](json&) {}), testing::IsEmpty());
    EXPECT_THAT(with_horizons(first, [](json& d) { d["horizons"][1]["covered_cells"] = 0; }),
                testing::Contains(testing::HasSubstr("horizon 1: covered_cells is 0")));
    EXPECT_THAT(with_horizons(first,
                              [](json& d) {
                                d["horizons"][2] = json::array({1, 2});
                              }),
                testing::Contains(testing::HasSubstr("horizon 2 is not an object")));
    EXPECT_THAT(with_horizons(first, [](json& d) { d["horizons"].erase(1); }),
                testing::Contains(testing::HasSubstr("horizons[1].index is 2")));
  }
}

TEST_F(RunRecordValidation, RefusesTextThatIsNotStrictJson) {
  const std::string text = doc_.dump();
  const auto says = [&](const std::string& bad, const std::string& message) {
    const auto problems = validate_run_record(bad, truth_);
    ASSERT_FALSE(problems.empty()) << message;
    EXPECT_NE(problems.front().find(message), std::string::npos) << problems.front();
    EXPECT_LT(problems.front().size(), 300U) << "keep messages short";
  };
  says(text + std::string("\0{garbage", 9), "a NUL byte");
  says("{\"format\": \"rhocop-run/1\", " + text.substr(1), "\"format\" appears twice");
  says(std::string(100000, '[') + std::string(100000, ']'), "nested deeper than");
  says(text.substr(0, text.size() / 2), "malformed JSON");
}

TEST(RunRecordFailures, AWholeTeamThatBrokeDownIsIncomplete) {
  const WorkspaceGrid truth(8, 8);
  MissionParams params;
  params.failures = {{0, 0}, {1, 0}};
  const MissionRecord record = run_mission(truth, "open", place_robots(truth, 2, 1), params);
  EXPECT_FALSE(record.metrics.complete);
  EXPECT_EQ(record.metrics.reachable_free_cells, 64);
  EXPECT_THAT(record.stop_reason, testing::HasSubstr("every robot has broken down"));
  const std::string text = run_record_to_json(record);
  const auto problems = validate_run_record(text, truth);
  EXPECT_TRUE(problems.empty()) << problems.front();
  json claimed = json::parse(text);
  claimed["metrics"]["complete"] = true;
  claimed["metrics"]["reachable_free_cells"] = 2;
  claimed["metrics"]["coverage_ratio"] = 1.0;
  const auto flagged = validate_run_record(claimed.dump(), truth);
  EXPECT_FALSE(flagged.empty());
}

}  // namespace
}  // namespace rhocop
