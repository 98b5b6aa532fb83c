// rhocop: the command-line front end. Only this layer prints and chooses
// exit statuses; the library reports problems by throwing rhocop::Error.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace rhocop::cli;
  CLI::App app{"rhocop: receding horizon multi-robot coverage of partially known workspaces",
               "rhocop"};
  app.set_version_flag("--version", std::string(rhocop::version()), "Print the version and exit");
  app.require_subcommand(1);
  const std::vector<Command> commands{add_info_command(app),  add_solve_command(app),
                                      add_run_command(app),   add_validate_command(app),
                                      add_bench_command(app), add_render_command(app)};
  // No option of any command means anything when empty: `--out ""` must
  // not quietly write nothing.
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    for (CLI::Option* option :
         command->get_options([](CLI::Option* o) { return o->get_type_size() > 0; })) {
      option->check(non_empty());
    }
  }
  // CLI11 would report a missing subcommand before an unknown option.
  if (argc > 1 && argv[1][0] == '-' && !app.get_option_no_throw(argv[1])) {
    std::cerr << "rhocop: unknown option " << argv[1] << " (see rhocop --help)\n";
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rhocop: " << e.what() << " (see rhocop --help)\n";
    return kExitUsage;
  }
  try {
    for (const Command& command : commands) {
      if (command.app->parsed()) {
        return command.run();
      }
    }
  } catch (const rhocop::FileError& e) {
    std::cerr << "rhocop: " << e.what() << '\n';
    return kExitFile;
  } catch (const rhocop::Error& e) {
    std::cerr << "rhocop: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "rhocop: out of memory\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rhocop: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::cerr << "rhocop: internal error\n";
    return rhocop::cli::kExitInternal;
  }
}
