#include "rhocop/core/logging.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <string>

namespace rhocop {
namespace {

std::shared_ptr<spdlog::logger> own_logger() {
  static const std::shared_ptr<spdlog::logger> own = [] {
    auto made = std::make_shared<spdlog::logger>(std::string(kLoggerName),
                                                 std::make_shared<spdlog::sinks::stderr_sink_mt>());
    made->set_level(spdlog::level::warn);
    made->set_pattern("rhocop [%l] %v");
    return made;
  }();
  return own;
}

std::mutex& guard() {
  static std::mutex m;
  return m;
}

std::shared_ptr<spdlog::logger>& current() {
  static std::shared_ptr<spdlog::logger> set;
  return set;
}

}  // namespace

std::shared_ptr<spdlog::logger> logger() {
  const std::lock_guard lock(guard());
  return current() ? current() : own_logger();
}

void set_logger(std::shared_ptr<spdlog::logger> logger) {
  const std::lock_guard lock(guard());
  current() = std::move(logger);
}

}  // namespace rhocop
