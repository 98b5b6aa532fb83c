#include "rhocop/views/global_view.hpp"

#include <fmt/format.h>

#include <functional>

#include "rhocop/core/error.hpp"

namespace rhocop {

GlobalView::GlobalView(int width, int height) : width_(width), height_(height) {
  check_workspace_dimensions(width, height);
  flags_.setZero(height, width);
}

GlobalView GlobalView::fully_observed(const WorkspaceGrid& truth) {
  GlobalView view(truth.width(), truth.height());
  view.flags_ = (truth.raw() == static_cast<std::uint8_t>(CellState::free))
                    .select(GridArray<std::uint8_t>::Constant(truth.height(), truth.width(),
                                                              cell_flags::kSeenFree),
                            GridArray<std::uint8_t>::Constant(truth.height(), truth.width(),
                                                              cell_flags::kSeenObstacle));
  return view;
}

void GlobalView::merge(const LocalView& local) {
  if (local.map_width() != width_ || local.map_height() != height_) {
    throw Error(fmt::format("a local view of a {} x {} map cannot merge into a {} x {} one",
                            local.map_width(), local.map_height(), width_, height_));
  }
  const GridRect& w = local.window();
  if (w.empty()) {
    return;
  }
  auto target = flags_.block(w.y0, w.x0, w.height(), w.width());
  target = target.binaryExpr(local.window_flags(), std::bit_or<std::uint8_t>{});
}

void GlobalView::revise(Cell c, Knowledge k) {
  if (!contains(c)) {
    throw Error(
        fmt::format("cell ({}, {}) is outside the {} x {} view", c.x, c.y, width_, height_));
  }
  std::uint8_t& f = flags_(c.y, c.x);
  f &= cell_flags::kCovered;
  if (k == Knowledge::free) {
    f |= cell_flags::kSeenFree;
  } else if (k == Knowledge::obstacle) {
    f |= cell_flags::kSeenObstacle | cell_flags::kRevisedObstacle;
  }
}

void GlobalView::revise(const OccupancyBelief& belief, const GridRect& area) {
  if (belief.width() != width_ || belief.height() != height_) {
    throw Error(fmt::format("a belief of a {} x {} map cannot revise a {} x {} view",
                            belief.width(), belief.height(), width_, height_));
  }
  const GridRect a = area.intersected({0, 0, width_ - 1, height_ - 1});
  for (int y = a.y0; y <= a.y1; ++y) {
    for (int x = a.x0; x <= a.x1; ++x) {
      revise({x, y}, belief.knowledge({x, y}));
    }
  }
}

void GlobalView::merge(std::span<const LocalView> locals) {
  for (const LocalView& local : locals) {
    merge(local);
  }
}

std::int64_t GlobalView::count(CoverageStatus s) const noexcept {
  std::int64_t n = 0;
  for (Eigen::Index i = 0; i < flags_.size(); ++i) {
    n += cell_flags::status(flags_.data()[i]) == s ? 1 : 0;
  }
  return n;
}

}  // namespace rhocop
