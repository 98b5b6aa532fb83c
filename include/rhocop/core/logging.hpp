#pragma once
/// @file
/// rhocop logs through one named spdlog logger, "rhocop", quiet by default
/// (warnings and errors only) so that a host program's output stays its
/// own. A host hands rhocop its own logger, or changes the level and sinks
/// of rhocop's. What is logged at which level (docs/architecture.md):
/// - info: a mission's start and end, and each horizon (its clusters,
///   length, coverage and planning time);
/// - debug: each cluster solve (status, nodes or rlimit use, time,
///   fallback), and each robot dropped;
/// - trace: also what the shares guidance gave each robot in each horizon
///   (its share, load and bias, the share it helps);
/// - warn: a plan that failed its check, a solve that fell back.

#include <memory>
#include <string_view>

namespace spdlog {
class logger;
}  // namespace spdlog

namespace rhocop {

/// The name of rhocop's own logger.
inline constexpr std::string_view kLoggerName = "rhocop";

/// The logger rhocop logs through: the one set_logger() gave, else its own
/// (named "rhocop", to standard error, at level warn). Thread-safe.
[[nodiscard]] std::shared_ptr<spdlog::logger> logger();

/// Makes rhocop log through `logger` from now on, with its level and
/// sinks; nullptr goes back to rhocop's own. Thread-safe.
void set_logger(std::shared_ptr<spdlog::logger> logger);

}  // namespace rhocop
