#include "bodymodel/parallel.hpp"

#include <fmt/format.h>

#include "bodymodel/error.hpp"

namespace bodymodel {

int resolveThreads(int requested) {
  if (requested < 0)
    throwInputError({}, fmt::format("threads must be 0 (one per hardware thread) or a positive count, got {}", requested));
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace bodymodel
