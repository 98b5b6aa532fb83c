// A consumer of the installed package: it must compile against the installed
// headers, link rhocop::rhocop and see the version it was built for. Its body
// is the README's example.
#include <rhocop/rhocop.hpp>

#include <iostream>
#include <string_view>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2 || rhocop::version() != std::string_view(argv[1])) {
    std::cerr << "version " << rhocop::version() << " is not the expected one\n";
    return 1;
  }
  const rhocop::WorkspaceGrid grid = rhocop::default_workspace();
  const rhocop::RangeFinder sensor(
      rhocop::default_range_finder(rhocop::MotionModelKind::turtlebot));
  const std::vector<rhocop::RobotState> path{{{1, 1}, rhocop::Heading::east},
                                             {{2, 1}, rhocop::Heading::east}};
  rhocop::GlobalView global(grid.width(), grid.height());
  global.merge(rhocop::sense_along(grid, std::span<const rhocop::RobotState>(path), sensor));
  const auto covered = global.count(rhocop::CoverageStatus::covered);
  const auto visible = global.count(rhocop::CoverageStatus::visible);
  if (covered != 2 || visible < 1) {
    std::cerr << "unexpected views: " << covered << " covered, " << visible << " visible\n";
    return 1;
  }
  std::cout << "rhocop " << rhocop::version() << ": " << covered << " covered, " << visible
            << " visible\n";
  return 0;
}
