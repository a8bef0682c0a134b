// Fuzz target of the DOF sequence reader and the dense sequence (spline, filter): any bytes give
// a finite dense sequence or a bodymodel::Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/dense_sequence.hpp"
#include "bodymodel/tracking/dof_sequence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const bodymodel::tracking::DofSequence keys = bodymodel::tracking::readDofSequence(in, "fuzz");
    bodymodel::tracking::SequenceOptions options;
    options.maxFields = 100'000;  // keeps each run fast; the limit itself is an Input error
    const bodymodel::tracking::DofSequence dense = bodymodel::tracking::denseDofSequence(keys, options);
    if (!dense.dof.allFinite()) __builtin_trap();  // finite keys must give finite fields
  } catch (const bodymodel::Error&) {
    // bad input is expected; anything else escapes and counts as a crash
  }
  return 0;
}
