#pragma once
// Threads, the way every stage uses them: a count that 0 turns into "what the hardware has",
// and a parallel loop whose results do not depend on how many threads ran it.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace bodymodel {

// The thread count asked for: any N >= 1, or 0 for one per hardware thread (at least 1).
// A negative count is an input error.
int resolveThreads(int requested);

// Runs f(k) for k in [0, count) on up to `threads` threads (the calling one among them), in
// contiguous blocks of at least `minBlock`; each f(k) must write only its own result, so what
// is computed does not depend on the thread count. The first exception thrown is rethrown.
template <typename F>
void parallelFor(std::size_t count, int threads, F&& f, std::size_t minBlock = 8) {
  const std::size_t blocks = std::min(static_cast<std::size_t>(std::max(threads, 1)), count / std::max<std::size_t>(minBlock, 1));
  if (blocks <= 1) {
    for (std::size_t k = 0; k < count; ++k) f(k);
    return;
  }
  std::vector<std::exception_ptr> failures(blocks);
  auto runBlock = [&](std::size_t b) {
    try {
      for (std::size_t k = count * b / blocks; k < count * (b + 1) / blocks; ++k) f(k);
    } catch (...) {
      failures[b] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t b = 1; b < blocks; ++b) workers.emplace_back(runBlock, b);
  runBlock(0);
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);
}

}  // namespace bodymodel
