#pragma once
/// @file
/// The threads a horizon's cluster problems are solved on.
#include <cstddef>
#include <functional>
#include <memory>

namespace rhocop {

/// Runs `task(0) .. task(count - 1)` on `threads` threads (0: every core):
/// a TBB arena. The ThreadSanitizer build (RHOCOP_STD_THREADS) uses plain
/// std::threads instead, since Debian's TBB is not instrumented and TSan
/// cannot see its synchronisation; what the solves share is the same.
/// A task is a whole cluster's solve or terminal values: the call through
/// std::function is one indirect call each.
class SolvePool {
 public:
  explicit SolvePool(int threads);
  ~SolvePool();
  SolvePool(SolvePool&&) noexcept;
  SolvePool& operator=(SolvePool&&) noexcept;
  SolvePool(const SolvePool&) = delete;
  SolvePool& operator=(const SolvePool&) = delete;

  void run(std::size_t count, const std::function<void(std::size_t)>& task);

 private:
  struct Threads;
  std::unique_ptr<Threads> threads_;
};

}  // namespace rhocop
