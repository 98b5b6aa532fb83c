// rhocop: the command-line front end. Only this layer prints and chooses
// exit statuses; the library reports problems by throwing rhocop::Error.

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rhocop/rhocop.hpp"

namespace {

/// rhocop's logger for this run: to standard error or `file`, at `level`.
void configure_logging(const std::string& level, const std::string& file) {
  std::shared_ptr<spdlog::sinks::sink> sink;
  if (file.empty()) {
    sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  } else {
    // spdlog would create the missing folders; --out and the rest refuse them.
    const auto folder = std::filesystem::absolute(file).parent_path();
    if (!std::filesystem::is_directory(folder)) {
      throw rhocop::FileError(file + ": cannot write the log: no folder " + folder.string());
    }
    try {
      sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, true);
    } catch (const spdlog::spdlog_ex& e) {
      throw rhocop::FileError(file + ": cannot write the log: " + e.what());
    }
  }
  auto made = std::make_shared<spdlog::logger>(std::string(rhocop::kLoggerName), sink);
  made->set_level(spdlog::level::from_str(level));
  made->set_pattern("[%H:%M:%S.%e] rhocop [%l] %v");
  made->flush_on(spdlog::level::info);
  rhocop::set_logger(std::move(made));
}

int run(int argc, char** argv) {
  using namespace rhocop::cli;
  CLI::App app{"rhocop: receding horizon multi-robot coverage of partially known workspaces",
               "rhocop"};
  app.set_version_flag("--version", std::string(rhocop::version()), "Print the version and exit");
  app.require_subcommand(1);
  std::string log_level = "warn";
  std::string log_file;
  app.add_option("--log-level", log_level,
                 "What the library logs: trace (each robot's share), debug (each solve), info "
                 "(each horizon), warn (default), "
                 "error or off (docs/architecture.md)")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->check(non_empty());
  app.add_option("--log-file", log_file, "Write the log to this file instead of standard error")
      ->check(non_empty());
  app.fallthrough();  // the two above may follow the command too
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
    configure_logging(log_level, log_file);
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
