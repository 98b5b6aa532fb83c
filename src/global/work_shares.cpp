#include "rhocop/global/work_shares.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <queue>
#include <utility>

#include <fmt/format.h>

#include "rhocop/core/error.hpp"

namespace rhocop {

namespace {

/// The states of a whole map: cell x headings, each with its successors
/// (forward search) or predecessors (backward search) under the model.
class MapStates {
 public:
  MapStates(int width, MotionModelKind motion)
      : width_(width), headings_(motion == MotionModelKind::turtlebot ? 4 : 1) {}

  [[nodiscard]] int headings() const noexcept { return headings_; }
  [[nodiscard]] std::int64_t index(Cell c, int h) const noexcept {
    return (std::int64_t{c.y} * width_ + c.x) * headings_ + h;
  }
  [[nodiscard]] Cell cell(std::int64_t s) const noexcept {
    const std::int64_t c = s / headings_;
    return {static_cast<int>(c % width_), static_cast<int>(c / width_)};
  }
  [[nodiscard]] int heading(std::int64_t s) const noexcept {
    return static_cast<int>(s % headings_);
  }

  /// Calls `visit(next_cell, next_heading)` for each one-step neighbour of
  /// (c, h): forward (or backward, for predecessors) and both rotations
  /// for turtlebots, the four moves for grid robots.
  template <typename Visit>
  void neighbours(Cell c, int h, bool backward, const Visit& visit) const {
    if (headings_ == 1) {
      for (Heading d : kHeadings) {
        visit(step(c, d), 0);
      }
      return;
    }
    const Cell ahead = heading_offset(static_cast<Heading>(h));
    visit(backward ? Cell{c.x - ahead.x, c.y - ahead.y} : Cell{c.x + ahead.x, c.y + ahead.y}, h);
    visit(c, (h + 1) % 4);
    visit(c, (h + 3) % 4);
  }

 private:
  int width_;
  int headings_;
};

/// The map with a border of impassable cells round it, so that a search
/// steps from cell to cell by adding an offset, with no bounds to check:
/// cell (x, y) is (y + 1) * stride + x + 1.
class PaddedMap {
 public:
  PaddedMap(const GlobalView& view, const GridArray<std::uint8_t>& blocked)
      : stride_(view.width() + 2),
        passable_(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(view.height() + 2),
                  0),
        work_(passable_.size(), 0) {
    for (int y = 0; y < view.height(); ++y) {
      for (int x = 0; x < view.width(); ++x) {
        const std::size_t i = index({x, y});
        passable_[i] = is_passable(view, blocked, {x, y}) ? 1 : 0;
        work_[i] = is_work(view, {x, y}) ? 1 : 0;
      }
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return passable_.size(); }
  [[nodiscard]] std::size_t index(Cell c) const noexcept {
    return static_cast<std::size_t>(c.y + 1) * static_cast<std::size_t>(stride_) +
           static_cast<std::size_t>(c.x + 1);
  }
  /// The offset of one step toward each heading, N E S W.
  [[nodiscard]] std::array<std::ptrdiff_t, 4> offsets() const noexcept {
    return {-std::ptrdiff_t{stride_}, 1, std::ptrdiff_t{stride_}, -1};
  }
  [[nodiscard]] bool passable(std::size_t i) const noexcept { return passable_[i] != 0; }
  [[nodiscard]] bool work(std::size_t i) const noexcept { return work_[i] != 0; }

 private:
  int stride_;
  std::vector<std::uint8_t> passable_;
  std::vector<std::uint8_t> work_;
};

/// Robot r's ticks per step: its `pace`, one when plans are untimed.
double ticks_per_step(std::span<const double> pace, std::size_t r) noexcept {
  return r < pace.size() ? pace[r] : 1.0;
}

}  // namespace

WorkShares partition_work(const GlobalView& view, std::span<const RobotState> states,
                          std::span<const std::uint8_t> operational,
                          const GridArray<std::uint8_t>& blocked,
                          std::span<const MotionModelKind> motions, std::span<const double> bias,
                          std::span<const double> pace) {
  const PaddedMap map(view, blocked);
  const std::size_t n = states.size();
  if (!pace.empty() && pace.size() != n) {
    throw Error(fmt::format("partition_work: {} paces for {} robots", pace.size(), n));
  }
  for (const double p : pace) {
    if (!std::isfinite(p) || p <= 0.0) {
      throw Error(
          fmt::format("partition_work: a pace of {} ticks a step; expected more than 0", p));
    }
  }
  // Turtlebots search (cell, heading) states; grid robots only heading 0.
  // A state is only ever settled by its cell's owner, so the two kinds of
  // search never meet in one state.
  std::vector<std::uint8_t> turns(n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    turns[r] = operational[r] != 0 && motions[r] == MotionModelKind::turtlebot ? 1 : 0;
  }
  const std::size_t headings = std::ranges::count(turns, 1) > 0 ? 4 : 1;
  const unsigned shift = headings == 4 ? 2 : 0;  // a state is cell << shift | heading
  const auto offsets = map.offsets();
  // Each cell's owner, -1 for none yet and kWall where no robot may go;
  // each state (cell * headings + heading, cells in the padded map's
  // order) kSettled, or the robot whose next layer holds it (so that a
  // state with several predecessors in one layer is queued once), or -1.
  // One load each where a search steps: the search is bound by memory.
  constexpr std::int32_t kWall = -2;
  constexpr std::int32_t kSettled = -2;
  std::vector<std::int32_t> owner;
  owner.reserve(map.size());
  for (std::size_t c = 0; c < map.size(); ++c) {
    owner.push_back(map.passable(c) ? -1 : kWall);
  }
  std::vector<std::int32_t> mark(map.size() * headings, -1);
  std::vector<int> nearest(n, -1);
  // Every step of robot r costs its pace, so each robot's search is a
  // breadth-first search whose layer d has key bias[r] + pace[r] x d; the
  // robots' layers are settled in the order of (key, robot), the order of
  // one Dijkstra search over all.
  std::vector<std::vector<std::size_t>> layer(n);
  std::vector<std::size_t> next;
  std::vector<int> depth(n, 0);
  using Front = std::pair<double, int>;  // (key of the robot's layer, robot)
  std::priority_queue<Front, std::vector<Front>, std::greater<>> fronts;
  for (std::size_t r = 0; r < n; ++r) {
    if (operational[r] == 0) {
      continue;
    }
    const std::size_t c = map.index(states[r].cell);
    owner[c] = static_cast<std::int32_t>(r);
    const std::size_t h = turns[r] == 0 ? 0 : static_cast<std::size_t>(states[r].heading);
    layer[r].push_back((c << shift) + h);
    fronts.emplace(bias[r], static_cast<int>(r));
  }
  while (!fronts.empty()) {
    const double key = fronts.top().first;
    const int r = fronts.top().second;
    fronts.pop();
    const auto robot = static_cast<std::size_t>(r);
    next.clear();
    const auto enqueue = [&](std::size_t cell, std::size_t h) {
      if (const std::int32_t o = owner[cell]; o != -1 && o != r) {
        return;  // a wall, or another robot's cell
      }
      const std::size_t t = (cell << shift) + h;
      if (mark[t] != kSettled && mark[t] != r) {
        mark[t] = r;
        next.push_back(t);
      }
    };
    for (const std::size_t s : layer[robot]) {
      if (mark[s] == kSettled) {
        continue;
      }
      const std::size_t c = s >> shift;
      if (owner[c] == -1) {
        owner[c] = r;
      } else if (owner[c] != r) {
        continue;  // another robot's cell: its own search settles the state
      }
      mark[s] = kSettled;
      if (nearest[robot] == -1 && map.work(c)) {
        nearest[robot] = depth[robot];
      }
      if (turns[robot] == 0) {
        for (const std::ptrdiff_t off : offsets) {
          enqueue(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + off), 0);
        }
      } else {
        const std::size_t h = s & (headings - 1);
        enqueue(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + offsets[h]), h);
        enqueue(c, (h + 1) % 4);
        enqueue(c, (h + 3) % 4);
      }
    }
    layer[robot].swap(next);
    ++depth[robot];
    if (!layer[robot].empty()) {
      fronts.emplace(key + ticks_per_step(pace, robot), r);
    }
  }
  WorkShares out;
  out.owner = GridArray<std::int32_t>::Constant(view.height(), view.width(), -1);
  out.cells.assign(n, {});
  out.nearest = std::move(nearest);
  for (int y = 0; y < view.height(); ++y) {
    for (int x = 0; x < view.width(); ++x) {
      const std::size_t c = map.index({x, y});
      out.owner(y, x) = std::max(owner[c], -1);
      if (owner[c] >= 0 && map.work(c)) {
        out.cells[static_cast<std::size_t>(owner[c])].push_back({x, y});
      }
    }
  }
  return out;
}

WorkShares partition_work(const GlobalView& view, std::span<const RobotState> states,
                          std::span<const std::uint8_t> operational,
                          const GridArray<std::uint8_t>& blocked, MotionModelKind motion,
                          std::span<const double> bias) {
  const std::vector<MotionModelKind> motions(states.size(), motion);
  return partition_work(view, states, operational, blocked, motions, bias);
}

std::vector<int> steps_from_work(const GlobalView& view, std::span<const RobotState> states,
                                 const GridArray<std::uint8_t>& blocked) {
  const PaddedMap map(view, blocked);
  std::vector<std::int32_t> steps(map.size(), -1);
  std::vector<std::size_t> queue;
  for (std::size_t c = 0; c < map.size(); ++c) {
    if (map.passable(c) && map.work(c)) {
      steps[c] = 0;
      queue.push_back(c);
    }
  }
  const auto offsets = map.offsets();
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const std::size_t c = queue[next];
    for (const std::ptrdiff_t off : offsets) {
      const auto d = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + off);
      if (map.passable(d) && steps[d] == -1) {
        steps[d] = steps[c] + 1;
        queue.push_back(d);
      }
    }
  }
  std::vector<int> out;
  out.reserve(states.size());
  for (const RobotState& st : states) {
    out.push_back(steps[map.index(st.cell)]);
  }
  return out;
}

double share_load(const WorkShares& shares, std::size_t r, std::span<const double> pace) noexcept {
  if (shares.cells[r].empty()) {
    return 0.0;
  }
  return ticks_per_step(pace, r) *
         (static_cast<double>(shares.cells[r].size()) + std::max(0, shares.nearest[r]));
}

namespace {

/// shares_to_help on a map built once for every round of assign_helpers.
std::vector<HelpChoice> help_search(const PaddedMap& map, std::span<const RobotState> states,
                                    const WorkShares& shares, std::span<const double> finish,
                                    std::span<const std::uint8_t> seeking,
                                    std::span<const double> pace, double min_left) {
  const std::size_t n = states.size();
  std::vector<HelpChoice> out(n);
  // The search ends once it has reached every robot that seeks.
  std::vector<std::uint8_t> sought(map.size(), 0);
  std::size_t unreached = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t c = map.index(states[r].cell);
    if (seeking[r] != 0 && sought[c] == 0) {
      sought[c] = 1;
      ++unreached;
    }
  }
  if (unreached == 0) {
    return out;
  }
  // Each share's wave starts `late` layers after the longest finish's, so
  // the first wave to reach a cell is the share with the most of its
  // finish left by a robot that walks from that cell (in steps).
  std::int64_t longest = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (!shares.cells[r].empty()) {
      longest = std::max(longest, static_cast<std::int64_t>(std::ceil(finish[r])));
    }
  }
  std::vector<std::int64_t> late(n, 0);
  std::vector<std::pair<std::int64_t, std::int32_t>> starts;  // (late, share)
  for (std::size_t r = 0; r < n; ++r) {
    if (!shares.cells[r].empty()) {
      late[r] = longest - static_cast<std::int64_t>(std::ceil(finish[r]));
      starts.emplace_back(late[r], static_cast<std::int32_t>(r));
    }
  }
  std::ranges::sort(starts);
  const auto offsets = map.offsets();
  std::vector<std::int32_t> label(map.size(), -1);
  std::vector<std::int64_t> layer_of(map.size(), -1);
  const auto reach = [&](std::size_t c, std::int32_t share, std::int64_t k,
                         std::vector<std::size_t>& into) {
    label[c] = share;
    layer_of[c] = k;
    into.push_back(c);
    unreached -= sought[c];
  };
  std::vector<std::size_t> layer;
  std::vector<std::size_t> next;
  std::size_t pending = 0;
  for (std::int64_t k = 0; unreached > 0 && (!layer.empty() || pending < starts.size()); ++k) {
    if (layer.empty()) {
      k = std::max(k, starts[pending].first);
    }
    for (; pending < starts.size() && starts[pending].first == k; ++pending) {
      const std::int32_t s = starts[pending].second;
      for (const Cell& c : shares.cells[static_cast<std::size_t>(s)]) {
        const std::size_t i = map.index(c);
        if (map.passable(i) && label[i] == -1) {
          reach(i, s, k, layer);
        }
      }
    }
    next.clear();
    for (const std::size_t c : layer) {
      for (const std::ptrdiff_t off : offsets) {
        const auto d = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + off);
        if (map.passable(d) && label[d] == -1) {
          reach(d, label[c], k + 1, next);
        }
      }
    }
    layer.swap(next);
  }
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t c = map.index(states[r].cell);
    if (seeking[r] == 0 || label[c] < 0) {
      continue;
    }
    const auto s = static_cast<std::size_t>(label[c]);
    const auto steps = static_cast<int>(layer_of[c] - late[s]);
    if (finish[s] - ticks_per_step(pace, r) * steps >= min_left) {
      out[r] = HelpChoice{label[c], steps};
    }
  }
  return out;
}

}  // namespace

std::vector<HelpChoice> shares_to_help(const GlobalView& view, std::span<const RobotState> states,
                                       const GridArray<std::uint8_t>& blocked,
                                       const WorkShares& shares, std::span<const double> finish,
                                       std::span<const std::uint8_t> seeking,
                                       std::span<const double> pace, double min_left) {
  return help_search(PaddedMap(view, blocked), states, shares, finish, seeking, pace, min_left);
}

std::vector<std::int32_t> assign_helpers(const GlobalView& view, std::span<const RobotState> states,
                                         std::span<const std::uint8_t> operational,
                                         const GridArray<std::uint8_t>& blocked,
                                         const WorkShares& shares, std::span<const double> pace,
                                         double min_left, int rounds) {
  const std::size_t n = states.size();
  std::vector<std::int32_t> helping(n, -1);
  std::vector<double> finish(n, 0.0);
  std::vector<std::uint8_t> seeking(n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    if (operational[r] != 0) {
      finish[r] = share_load(shares, r, pace);
      seeking[r] = shares.cells[r].empty() ? 1 : 0;
    }
  }
  if (std::ranges::count(seeking, 1) == 0) {
    return helping;
  }
  const PaddedMap map(view, blocked);
  for (int round = 0; round < rounds; ++round) {
    const std::vector<HelpChoice> choices =
        help_search(map, states, shares, finish, seeking, pace, min_left);
    // Per share: the robot that arrives with the most left, and how much.
    std::vector<std::int32_t> best(n, -1);
    std::vector<double> left(n, 0.0);
    for (std::size_t r = 0; r < n; ++r) {
      if (choices[r].share < 0) {
        continue;
      }
      const auto s = static_cast<std::size_t>(choices[r].share);
      const double l = finish[s] - ticks_per_step(pace, r) * choices[r].steps;
      if (best[s] < 0 || l > left[s]) {
        best[s] = static_cast<std::int32_t>(r);
        left[s] = l;
      }
    }
    bool sent = false;
    for (std::size_t s = 0; s < n; ++s) {
      if (best[s] >= 0) {
        const auto r = static_cast<std::size_t>(best[s]);
        helping[r] = static_cast<std::int32_t>(s);
        seeking[r] = 0;
        finish[s] -= 0.5 * left[s];
        sent = true;
      }
    }
    if (!sent) {
      break;
    }
  }
  return helping;
}

void balance_biases(const WorkShares& shares, std::span<const std::uint8_t> operational,
                    std::span<const int> to_work, std::span<const double> pace,
                    std::span<double> bias, double limit, double min_share) {
  const std::size_t n = bias.size();
  std::vector<double> load(n, 0.0);
  double total = 0.0;
  std::size_t work = 0;
  int robots = 0;
  int sharing = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (operational[r] == 0) {
      continue;
    }
    ++robots;
    const double ticks = ticks_per_step(pace, r);
    if (shares.cells[r].empty()) {
      // No work in its share: it would still have to travel to the
      // nearest. Counted as no load, its bias would fall every horizon
      // until it took a region from a robot nearer, then rise until
      // another took it, and far robots would pass the region round.
      load[r] = ticks * (r < to_work.size() ? std::max(0, to_work[r]) : 0);
      continue;
    }
    load[r] = share_load(shares, r, pace);
    total += load[r];
    work += shares.cells[r].size();
    ++sharing;
  }
  if (sharing == 0 || total <= 0.0) {
    return;
  }
  if (static_cast<double>(work) < min_share * robots) {
    // Too little work left to share: the nearest robot takes each cell,
    // and the biases fade rather than push cells to robots farther away.
    for (double& b : bias) {
      b *= 0.5;
    }
    return;
  }
  // The mean load of the robots with work; a robot without pulls work to
  // itself only where it would carry less than that.
  const double mean = total / sharing;
  // A share's area changes by about its perimeter per step of bias.
  const double perimeter = 2.0 * std::sqrt(mean) + 1.0;
  for (std::size_t r = 0; r < n; ++r) {
    if (operational[r] == 0) {
      continue;
    }
    // In cells of the robot's own pace: what its share should give up.
    const double excess = shares.cells[r].empty() ? std::min(0.0, load[r] - mean) : load[r] - mean;
    bias[r] =
        std::clamp(bias[r] + 0.5 * excess / (ticks_per_step(pace, r) * perimeter), -limit, limit);
  }
}

namespace {

/// A target cell of a search and the steps it starts at.
struct Seed {
  Cell cell;
  std::int32_t start = 0;
};

/// steps_to_targets from the given seeds only, each `start` steps from a
/// target: a backward search from the seeds that expands its states in
/// order of their steps plus their Manhattan distance to the box, a lower
/// bound on the steps still to go that changes by at most one a step (A*
/// toward the box, all of whose states it wants). Each state is settled
/// at its fewest steps, and the search ends once every passable state of
/// the box is settled: states that could only lead to the box later than
/// its last state are never expanded, and a seed joins only when the
/// search comes to its order, so that a far target costs only its place
/// in a bucket. Without that order a far robot's search would sweep every
/// state nearer its targets than it is.
GridArray<std::int32_t> steps_from_seeds(const GlobalView& view,
                                         const GridArray<std::uint8_t>& blocked,
                                         const MapStates& map, std::span<const Seed> seeds,
                                         const GridRect& box) {
  const int headings = map.headings();
  GridArray<std::int32_t> out =
      GridArray<std::int32_t>::Constant(box.height(), Eigen::Index{box.width()} * headings, -1);
  std::int64_t wanted = 0;
  for (int y = box.y0; y <= box.y1; ++y) {
    for (int x = box.x0; x <= box.x1; ++x) {
      wanted += is_passable(view, blocked, {x, y}) ? headings : 0;
    }
  }
  const auto to_box = [&](Cell c) {
    return std::max({box.x0 - c.x, 0, c.x - box.x1}) + std::max({box.y0 - c.y, 0, c.y - box.y1});
  };
  // Scratch per thread, reset through what a search touched, so that it
  // costs what it explores rather than the map's size: each state's
  // fewest steps so far, the states reached, and by order (steps plus the
  // distance to the box) the states to expand and the seeds to join.
  thread_local std::vector<std::int32_t> steps;
  thread_local std::vector<std::int64_t> reached;
  thread_local std::vector<std::vector<std::int64_t>> open;
  thread_local std::vector<std::vector<std::size_t>> joining;
  steps.resize(static_cast<std::size_t>(map.index({0, view.height()}, 0)), -1);
  reached.clear();
  std::size_t last = 0;  // the highest order holding anything
  const auto bucket = [&](auto& buckets, std::int32_t order) -> auto& {
    const auto o = static_cast<std::size_t>(order);
    if (o >= buckets.size()) {
      buckets.resize(o + 1);
    }
    last = std::max(last, o);
    return buckets[o];
  };
  const auto relax = [&](std::int64_t s, Cell c, std::int32_t d) {
    std::int32_t& known = steps[static_cast<std::size_t>(s)];
    if (known == -1) {
      reached.push_back(s);
    } else if (known <= d) {
      return;
    }
    known = d;
    bucket(open, d + to_box(c)).push_back(s);
  };
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    bucket(joining, seeds[i].start + to_box(seeds[i].cell)).push_back(i);
  }
  for (std::size_t order = 0; order <= last && wanted > 0; ++order) {
    if (order < joining.size()) {
      for (const std::size_t i : joining[order]) {
        for (int h = 0; h < headings; ++h) {
          relax(map.index(seeds[i].cell, h), seeds[i].cell, seeds[i].start);
        }
      }
    }
    // Expanding a state may add to its own order: index, not iterators.
    for (std::size_t k = 0; order < open.size() && k < open[order].size() && wanted > 0; ++k) {
      const std::int64_t s = open[order][k];
      const Cell c = map.cell(s);
      const std::int32_t d = steps[static_cast<std::size_t>(s)];
      const std::int32_t its_order = d + to_box(c);
      if (static_cast<std::size_t>(its_order) != order) {
        continue;  // reached again in fewer steps since, and expanded then
      }
      if (box.contains(c)) {
        out(c.y - box.y0, (c.x - box.x0) * headings + map.heading(s)) = d;
        --wanted;
      }
      // Backward: the states from which one step leads to (c, h).
      map.neighbours(c, map.heading(s), true, [&](Cell prev, int h) {
        if (is_passable(view, blocked, prev)) {
          relax(map.index(prev, h), prev, d + 1);
        }
      });
    }
  }
  for (const std::int64_t s : reached) {
    steps[static_cast<std::size_t>(s)] = -1;
  }
  for (std::size_t o = 0; o <= last; ++o) {
    if (o < open.size()) {
      open[o].clear();
    }
    if (o < joining.size()) {
      joining[o].clear();
    }
  }
  return out;
}

}  // namespace

GridArray<std::int32_t> steps_to_targets(const GlobalView& view,
                                         const GridArray<std::uint8_t>& blocked,
                                         MotionModelKind motion, std::span<const Cell> targets,
                                         const GridRect& box) {
  return steps_to_targets(view, blocked, motion, targets, {}, 0, box);
}

GridArray<std::int32_t> steps_to_targets(const GlobalView& view,
                                         const GridArray<std::uint8_t>& blocked,
                                         MotionModelKind motion, std::span<const Cell> targets,
                                         std::span<const Cell> preferred, int slack,
                                         const GridRect& box) {
  if (slack < 0) {
    throw Error(
        fmt::format("steps_to_targets: slack {} is negative; preferred cells can only "
                    "count nearer than the other targets",
                    slack));
  }
  const MapStates map(view.width(), motion);
  // Without preferred cells the slack would only add to every state.
  const int late = preferred.empty() ? 0 : slack;
  std::vector<Seed> seeds;
  seeds.reserve(preferred.size() + targets.size());
  for (const Cell& c : preferred) {
    seeds.push_back({c, 0});
  }
  for (const Cell& c : targets) {
    seeds.push_back({c, late});
  }
  return steps_from_seeds(view, blocked, map, seeds, box);
}

std::vector<Cell> edge_cells(const GlobalView& view, std::span<const Cell> cells) {
  std::vector<Cell> out;
  for (const Cell& c : cells) {
    int closed = 0;
    for (const Heading h : kHeadings) {
      const Cell d = step(c, h);
      closed += !view.contains(d) || !is_work(view, d) ? 1 : 0;
    }
    if (closed >= 2) {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace rhocop
