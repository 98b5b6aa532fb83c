#include "rhocop/experiments/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <fmt/format.h>

namespace rhocop {
namespace {

std::string pm(const SampleStat& s, int digits) {
  return fmt::format("{:.{}f} ± {:.{}f}", s.mean, digits, s.std, digits);
}

std::string ratio(double ours, double theirs) {
  return theirs > 0.0 ? fmt::format("{:.3g}", ours / theirs) : std::string("-");
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text) {
    quoted += c;
    if (c == '"') {
      quoted += '"';
    }
  }
  return quoted + '"';
}

// A Markdown table cell: one line, no column separators.
std::string md_cell(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '|', '/');
  return text;
}

// Percent of a share, with the peer's beside it when there is one.
std::string percent(const SampleStat& ours, std::optional<double> theirs) {
  std::string cell = fmt::format("{:.1f}", 100.0 * ours.mean);
  return theirs ? cell + fmt::format(" ({:.1f})", 100.0 * *theirs) : cell;
}

// Where each row's robot-steps went.
std::string behaviour_table(std::span<const SuiteRow> rows,
                            std::span<const BenchRowSummary> summaries, bool peer) {
  std::string md = "\n## Where the steps went\n\n";
  md += peer ? "Shares of robot-steps in percent, the peer's in brackets. "
             : "Shares of robot-steps in percent. ";
  md +=
      "Forward steps onto covered cells are a share of the forward steps; a horizon without "
      "gain covered no new cell; a dropped robot is one the planner set aside (Eq. 14) while "
      "work was left.\n\n"
      "| row | robots | forward % | onto covered % | rotate % | wait % | horizons without gain "
      "| robots dropped |\n|---|---|---|---|---|---|---|---|\n";
  for (const BenchRowSummary& s : summaries) {
    const SuiteRow& row = rows[s.row];
    const auto theirs = [&](double PeerRow::*share) -> std::optional<double> {
      if (row.peer) {
        return (*row.peer).*share;
      }
      return std::nullopt;
    };
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} |\n", row.map, row.robots,
        percent(s.forward_share, theirs(&PeerRow::forward_share)),
        percent(s.forward_onto_covered_share, theirs(&PeerRow::forward_onto_covered_share)),
        percent(s.rotate_share, theirs(&PeerRow::rotate_share)),
        percent(s.wait_share, theirs(&PeerRow::wait_share)), s.horizons_without_gain.mean,
        s.dropped_robots.mean);
  }
  return md;
}

// What the peer columns are, and the geometric mean of our THL over the
// peer's across the rows that completed.
std::string peer_note(std::span<const SuiteRow> rows, std::span<const BenchRowSummary> summaries) {
  double log_sum = 0.0;
  double highest = 0.0;
  std::string highest_row;
  int n = 0;
  for (const BenchRowSummary& s : summaries) {
    const SuiteRow& row = rows[s.row];
    if (!row.peer || s.runs == 0 || row.peer->total_horizon_length <= 0.0) {
      continue;
    }
    const double r = s.total_horizon_length.mean / row.peer->total_horizon_length;
    log_sum += std::log(r);
    ++n;
    if (r > highest) {
      highest = r;
      highest_row = row.id;
    }
  }
  std::string md =
      "\nPeer: an online assignment-based planner (GAMRCPP) with 4-neighbour sensing and the "
      "same turtlebot primitives, from the same starts facing south, on the same machine "
      "(docs/benchmarks.md); ratio = ours / peer.\n";
  if (n > 0) {
    md += fmt::format(
        "\nTHL over the peer's: geometric mean {:.3f} over {} row(s), highest {:.3f} ({}).\n",
        std::exp(log_sum / n), n, highest, highest_row);
  }
  return md;
}

}  // namespace

SampleStat sample_stat(std::span<const double> values) {
  SampleStat s;
  if (values.empty()) {
    return s;
  }
  const auto n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (values.size() > 1) {
    double sum = 0.0;
    for (const double v : values) {
      sum += (v - s.mean) * (v - s.mean);
    }
    s.std = std::sqrt(sum / (n - 1.0));
  }
  return s;
}

double coverage_floor(std::int64_t free_cells, int robots) noexcept {
  if (robots <= 0) {
    return 0.0;
  }
  return static_cast<double>(std::max<std::int64_t>(0, free_cells - robots)) / robots;
}

std::vector<BenchRowSummary> summarize_bench(std::span<const SuiteRow> rows,
                                             std::span<const BenchMission> missions) {
  std::vector<BenchRowSummary> summaries;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    BenchRowSummary s;
    s.row = r;
    std::vector<double> it, plan, per_h, thl, apl, cov, floor;
    std::vector<double> forward, onto_covered, rotate, wait, no_gain, dropped;
    std::vector<double> makespan, idle, planner_busy;
    for (const BenchMission& m : missions) {
      if (m.row != r) {
        continue;
      }
      if (m.metrics) {
        cov.push_back(100.0 * m.metrics->coverage_ratio);
      }
      if (!m.succeeded()) {
        ++s.failures;
        continue;
      }
      const MissionMetrics& x = *m.metrics;
      ++s.runs;
      it.push_back(x.iterations);
      plan.push_back(x.planning_time_s);
      per_h.push_back(1000.0 * x.planning_time_s / std::max(1, x.iterations));
      s.max_horizon_planning_ms =
          std::max(s.max_horizon_planning_ms, 1000.0 * m.max_horizon_planning_s);
      thl.push_back(static_cast<double>(x.total_horizon_length));
      apl.push_back(x.avg_path_length);
      const double f = coverage_floor(m.free_cells, rows[r].robots);
      floor.push_back(f > 0.0 ? static_cast<double>(x.total_horizon_length) / f : 0.0);
      const MissionBehaviour& b = x.behaviour;
      forward.push_back(b.share(b.forward_steps));
      onto_covered.push_back(b.forward_onto_covered_share());
      rotate.push_back(b.share(b.rotate_steps));
      wait.push_back(b.share(b.wait_steps));
      no_gain.push_back(b.horizons_without_gain);
      dropped.push_back(b.dropped_robots);
      makespan.push_back(static_cast<double>(x.makespan_ticks));
      idle.push_back(x.robot_idle_share);
      planner_busy.push_back(x.planner_busy_share);
    }
    s.iterations = sample_stat(it);
    s.planning_time_s = sample_stat(plan);
    s.planning_per_horizon_ms = sample_stat(per_h);
    s.total_horizon_length = sample_stat(thl);
    s.avg_path_length = sample_stat(apl);
    s.coverage_percent = sample_stat(cov);
    s.floor_multiple = sample_stat(floor);
    s.forward_share = sample_stat(forward);
    s.forward_onto_covered_share = sample_stat(onto_covered);
    s.rotate_share = sample_stat(rotate);
    s.wait_share = sample_stat(wait);
    s.horizons_without_gain = sample_stat(no_gain);
    s.dropped_robots = sample_stat(dropped);
    s.makespan_ticks = sample_stat(makespan);
    s.robot_idle_share = sample_stat(idle);
    s.planner_busy_share = sample_stat(planner_busy);
    summaries.push_back(s);
  }
  return summaries;
}

std::string bench_csv(std::span<const SuiteRow> rows, std::span<const BenchMission> missions) {
  std::string csv =
      "row,map,mode,robots,seed,status,iterations,planning_time_s,max_horizon_planning_s,"
      "total_horizon_length,avg_path_length,total_path_length,covered_cells,reachable_free_cells,"
      "coverage,floor,wait_share,rotate_share,forward_share,forward_onto_covered_share,"
      "horizons_without_gain,dropped_robots,dropped_robot_steps,makespan_ticks,robot_idle_share,"
      "planner_busy_share,wall_time_s,stop_reason,record\n";
  for (const BenchMission& m : missions) {
    const SuiteRow& row = rows[m.row];
    csv += fmt::format("{},{},{},{},{},{},", csv_field(row.id), csv_field(row.map),
                       mission_mode_name(row.mode), row.robots, m.seed,
                       m.succeeded() ? "complete" : (m.metrics ? "incomplete" : "error"));
    if (m.metrics) {
      const MissionMetrics& x = *m.metrics;
      csv += fmt::format("{},{:.6f},{:.6f},{},{:.4f},{},{},{},{:.6f},{:.4f},", x.iterations,
                         x.planning_time_s, m.max_horizon_planning_s, x.total_horizon_length,
                         x.avg_path_length, x.total_path_length, x.covered_cells,
                         x.reachable_free_cells, x.coverage_ratio,
                         coverage_floor(m.free_cells, row.robots));
      const MissionBehaviour& b = x.behaviour;
      csv += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{},{},{},", b.share(b.wait_steps),
                         b.share(b.rotate_steps), b.share(b.forward_steps),
                         b.forward_onto_covered_share(), b.horizons_without_gain, b.dropped_robots,
                         b.dropped_robot_steps);
      csv += row.types.empty() ? std::string(",,,")
                               : fmt::format("{},{:.6f},{:.6f},", x.makespan_ticks,
                                             x.robot_idle_share, x.planner_busy_share);
    } else {
      csv += std::string(20, ',');
    }
    csv += fmt::format("{:.3f},{},{}\n", m.wall_time_s, csv_field(m.stop_reason),
                       csv_field(m.record.generic_string()));
  }
  return csv;
}

namespace {

/// The team rows in ticks: the types, the makespan, where the robot-ticks
/// and the planner's ticks went.
std::string team_table(std::span<const SuiteRow> rows, std::span<const BenchRowSummary> summaries) {
  std::string md;
  for (const BenchRowSummary& s : summaries) {
    const SuiteRow& row = rows[s.row];
    if (row.types.empty()) {
      continue;
    }
    if (md.empty()) {
      md = "\n## Teams in ticks\n\nOn the synchronous schedule every step lasts as long as its "
           "slowest primitive; on the asynchronous one robots ask for plans as theirs run out. "
           "Robot i has type i mod the types' number. Idle robot-ticks ran no move or "
           "rotation.\n\n| row | robots | schedule | types (motion, ticks a move) | makespan "
           "ticks | robots idle % | planner busy % |\n|---|---|---|---|---|---|---|\n";
    }
    std::string types;
    for (const RobotType& t : row.types) {
      types += fmt::format("{}{} ({}, {})", types.empty() ? "" : ", ", t.name,
                           motion_model_name(t.motion), t.durations.forward);
    }
    SampleStat idle = s.robot_idle_share;
    SampleStat busy = s.planner_busy_share;
    for (SampleStat* share : {&idle, &busy}) {
      share->mean *= 100.0;
      share->std *= 100.0;
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", row.id, row.robots,
                      team_schedule_name(row.schedule), types, pm(s.makespan_ticks, 1), pm(idle, 1),
                      pm(busy, 1));
  }
  return md;
}

}  // namespace

std::string bench_markdown(const BenchContext& context, std::span<const SuiteRow> rows,
                           std::span<const BenchRowSummary> summaries,
                           std::span<const BenchMission> missions) {
  const bool paper =
      std::any_of(rows.begin(), rows.end(), [](const SuiteRow& r) { return r.paper.has_value(); });
  const bool peer =
      std::any_of(rows.begin(), rows.end(), [](const SuiteRow& r) { return r.peer.has_value(); });
  std::string md = fmt::format("# rhocop bench: suite `{}`\n\n", context.suite);
  const std::string seeds =
      fmt::format("{} seed(s) per row ({}..{})", context.seeds, context.first_seed,
                  std::int64_t{context.first_seed} + context.seeds - 1);
  if (context.collected_folders > 0) {
    md += fmt::format(
        "{}, each mission a job of its own, collected from {} "
        "folder(s); {}; {:.1f} s of missions in all.\n\nRun again with `{}`.\n\n",
        seeds, context.collected_folders, context.machine, context.wall_time_s, context.command);
  } else {
    md += fmt::format(
        "{}, {} mission(s) side by side, {} solver thread(s) each; {}; "
        "{:.1f} s in all{}.\n\nRun again with `{}`.\n\n",
        seeds, context.jobs,
        context.threads == 0 ? std::string("every core's") : std::to_string(context.threads),
        context.machine, context.wall_time_s,
        context.peak_rss_mib
            ? fmt::format(", the process at most {:.0f} MiB resident", *context.peak_rss_mib)
            : std::string(),
        context.command);
  }
  md +=
      "Each cell is the mean ± standard deviation over the seeds whose mission completed. "
      "Planning time is the global planner's wall time summed over the mission; total horizon "
      "length (THL) is the mission's duration in steps; APL the average path length; "
      "floor = THL / ((free cells - robots) / robots).\n\n";

  if (paper) {
    md +=
        "| row | mode | robots | runs | iterations | paper | ratio | planning s | paper | ratio "
        "| THL | paper | ratio | APL | paper | ratio | coverage % | floor |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  } else {
    md +=
        "| row | robots | runs | iterations | planning s | per horizon ms | slowest horizon ms "
        "| THL | APL | coverage % | floor |";
    md += peer ? " peer THL | ratio | peer planning s | ratio |\n" : "\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|";
    md += peer ? "---|---|---|---|\n" : "\n";
  }
  for (const BenchRowSummary& s : summaries) {
    const SuiteRow& row = rows[s.row];
    const std::string runs = s.failures == 0 ? std::to_string(s.runs)
                                             : fmt::format("{} ({} failed)", s.runs, s.failures);
    if (paper) {
      const PaperRow p = row.paper.value_or(PaperRow{});
      md += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | "
          "{:.2f} |\n",
          row.map, mission_mode_name(row.mode), row.robots, runs, pm(s.iterations, 1),
          fmt::format("{:.1f} ± {:.1f}", p.iterations.mean, p.iterations.std),
          ratio(s.iterations.mean, p.iterations.mean), pm(s.planning_time_s, 3),
          fmt::format("{:.1f} ± {:.1f}", p.planning_time_s.mean, p.planning_time_s.std),
          ratio(s.planning_time_s.mean, p.planning_time_s.mean), pm(s.total_horizon_length, 1),
          fmt::format("{:.1f} ± {:.1f}", p.total_horizon_length.mean, p.total_horizon_length.std),
          ratio(s.total_horizon_length.mean, p.total_horizon_length.mean), pm(s.avg_path_length, 1),
          fmt::format("{:.1f} ± {:.1f}", p.path_length.mean, p.path_length.std),
          ratio(s.avg_path_length.mean, p.path_length.mean), pm(s.coverage_percent, 1),
          s.floor_multiple.mean);
    } else {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {:.1f} | {} | {} | {} | {:.2f} |", row.map,
                        row.robots, runs, pm(s.iterations, 1), pm(s.planning_time_s, 3),
                        pm(s.planning_per_horizon_ms, 2), s.max_horizon_planning_ms,
                        pm(s.total_horizon_length, 1), pm(s.avg_path_length, 1),
                        pm(s.coverage_percent, 1), s.floor_multiple.mean);
      if (peer) {
        md += row.peer
                  ? fmt::format(" {:.0f} | {} | {:.3f} | {} |", row.peer->total_horizon_length,
                                ratio(s.total_horizon_length.mean, row.peer->total_horizon_length),
                                row.peer->planning_time_s,
                                ratio(s.planning_time_s.mean, row.peer->planning_time_s))
                  : std::string(" - | - | - | - |");
      }
      md += '\n';
    }
  }
  if (paper) {
    md +=
        "\nPaper: Table VIII of Das and Saha (ICCPS 2018), on an i7-4770 with 8 threads; "
        "ratio = ours / paper (below 1 is better for every column).\n";
  }
  if (peer) {
    md += peer_note(rows, summaries);
  }
  md += behaviour_table(rows, summaries, peer);
  md += team_table(rows, summaries);
  std::string failures;
  for (const BenchMission& m : missions) {
    if (!m.succeeded()) {
      failures += fmt::format("- {} seed {}: {}\n", rows[m.row].id, m.seed, md_cell(m.stop_reason));
    }
  }
  md += failures.empty() ? "\nEvery mission completed.\n" : "\n## Failed missions\n\n" + failures;
  return md;
}

}  // namespace rhocop
