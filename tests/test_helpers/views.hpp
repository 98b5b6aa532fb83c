#pragma once
// Global views drawn from characters, for tests of what the planner makes
// of a view.

#include <string>
#include <vector>

#include "rhocop/views/global_view.hpp"
#include "rhocop/views/local_view.hpp"

namespace rhocop::test {

/// A view drawn from characters: 'c' covered, 'v' visible free, '@' known
/// obstacle, '?' unexplored.
inline GlobalView view_of(const std::vector<std::string>& rows) {
  const int w = static_cast<int>(rows.front().size());
  const int h = static_cast<int>(rows.size());
  GlobalView view(w, h);
  LocalView local(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      switch (rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]) {
        case 'c': local.mark_covered({x, y}); break;
        case 'v': local.record({{x, y}, 0.0}); break;
        case '@': local.record({{x, y}, 1.0}); break;
        default: break;
      }
    }
  }
  view.merge(local);
  return view;
}

}  // namespace rhocop::test
