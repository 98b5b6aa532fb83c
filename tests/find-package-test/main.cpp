// A consumer of the installed package: it must compile against the installed
// headers, link rhocop::rhocop and see the version it was built for.
#include <rhocop/rhocop.hpp>

#include <iostream>
#include <string_view>

int main(int argc, char** argv) {
  if (argc != 2 || rhocop::version() != std::string_view(argv[1])) {
    std::cerr << "version " << rhocop::version() << " is not the expected one\n";
    return 1;
  }
  const rhocop::WorkspaceSummary s = rhocop::summarize(rhocop::default_workspace());
  if (s.free_cells <= 0 || s.largest_component != s.free_cells) {
    std::cerr << "the default workspace is not what it should be\n";
    return 1;
  }
  std::cout << "rhocop " << rhocop::version() << ": " << s.free_cells << " free cells\n";
  return 0;
}
