#pragma once
/// @file
/// The threads a horizon's cluster problems are solved on. A private
/// header: it is the only one that includes TBB.
#include <cstddef>

#if RHOCOP_STD_THREADS
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>
#else
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#endif

namespace rhocop {

/// Runs `task(0) .. task(count - 1)` on `threads` threads (0: every core):
/// a TBB arena. The ThreadSanitizer build (RHOCOP_STD_THREADS, defined for
/// every file of the library alike) uses plain std::threads instead, since
/// Debian's TBB is not instrumented and TSan cannot see its
/// synchronisation; what the solves share is the same. `run` is a
/// template so that each task's body is compiled into the loop: through
/// a std::function, the held-out missions planned 1-2 % slower.
class SolvePool {
 public:
#if RHOCOP_STD_THREADS
  explicit SolvePool(int threads)
      : threads_(threads > 0 ? static_cast<unsigned>(threads)
                             : std::max(1U, std::thread::hardware_concurrency())) {}

  template <typename Task>
  void run(std::size_t count, const Task& task) {
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i = next++; i < count; i = next++) {
        task(i);
      }
    };
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(threads_, count); ++t) {
      pool.emplace_back(work);
    }
    work();
  }

 private:
  unsigned threads_;
#else
  explicit SolvePool(int threads) : arena_(threads > 0 ? threads : tbb::task_arena::automatic) {}

  template <typename Task>
  void run(std::size_t count, const Task& task) {
    arena_.execute([&] { tbb::parallel_for(std::size_t{0}, count, task); });
  }

 private:
  tbb::task_arena arena_;
#endif
};

}  // namespace rhocop
