#include "global/solve_pool.hpp"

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

#if RHOCOP_STD_THREADS
struct SolvePool::Threads {
  unsigned count;
};

SolvePool::SolvePool(int threads)
    : threads_(std::make_unique<Threads>(
          Threads{threads > 0 ? static_cast<unsigned>(threads)
                              : std::max(1U, std::thread::hardware_concurrency())})) {}

void SolvePool::run(std::size_t count, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      task(i);
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(threads_->count, count); ++t) {
    pool.emplace_back(work);
  }
  work();
}
#else
struct SolvePool::Threads {
  tbb::task_arena arena;
};

SolvePool::SolvePool(int threads)
    : threads_(std::make_unique<Threads>(
          Threads{tbb::task_arena(threads > 0 ? threads : tbb::task_arena::automatic)})) {}

void SolvePool::run(std::size_t count, const std::function<void(std::size_t)>& task) {
  threads_->arena.execute([&] { tbb::parallel_for(std::size_t{0}, count, task); });
}
#endif

SolvePool::~SolvePool() = default;
SolvePool::SolvePool(SolvePool&&) noexcept = default;
SolvePool& SolvePool::operator=(SolvePool&&) noexcept = default;

}  // namespace rhocop
