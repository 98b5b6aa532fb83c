#pragma once
// SIGINT, SIGTERM (timeout, systemd, batch schedulers) and SIGHUP while a
// command runs: they become a stop request, so that a mission or a bench
// ends cleanly and writes what it has.

#include <array>
#include <chrono>
#include <csignal>
#include <stop_token>
#include <thread>

#include "commands.hpp"

namespace rhocop::cli {

// The handler only notes the signal; a watcher thread turns it into the
// stop request.
inline volatile std::sig_atomic_t interrupt_requested = 0;

extern "C" inline void on_interrupt(int signal) {
  interrupt_requested = signal;
}

constexpr std::array<int, 3> kStopSignals{SIGINT, SIGTERM, SIGHUP};

class InterruptWatch {
 public:
  InterruptWatch() {
    interrupt_requested = 0;
    for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
      previous_[i] = std::signal(kStopSignals[i], on_interrupt);
    }
    watcher_ = std::jthread([this](const std::stop_token& done) {
      while (!done.stop_requested()) {
        if (interrupt_requested != 0) {
          source_.request_stop();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;
  ~InterruptWatch() {
    watcher_.request_stop();
    watcher_.join();
    for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
      std::signal(kStopSignals[i], previous_[i]);
    }
  }
  [[nodiscard]] std::stop_token token() const { return source_.get_token(); }
  /// The exit status a shell reports for the signal that stopped the
  /// mission: 128 + its number (130 for SIGINT, 143 for SIGTERM).
  [[nodiscard]] static int exit_status() {
    return interrupt_requested != 0 ? 128 + interrupt_requested : kExitInterrupted;
  }

 private:
  std::stop_source source_;
  std::array<void (*)(int), kStopSignals.size()> previous_{};
  std::jthread watcher_;
};

}  // namespace rhocop::cli
