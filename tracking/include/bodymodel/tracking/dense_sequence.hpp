#pragma once
// Key fields to every field: cubic-spline interpolation of each DOF, then optionally the
// zero-phase Butterworth low-pass the source workflow used to remove manual jitter.
#include <cstddef>

#include "bodymodel/tracking/dof_sequence.hpp"

namespace bodymodel::tracking {

struct SequenceOptions {
  bool filter = true;                        // on by default, as the source workflow smoothed every sequence
  int order = 5;                             // Butterworth order (each pass; zero-phase doubles its effect)
  double cornerHz = 6.0;                     // the -3 dB corner of one pass (-6 dB after both)
  double fieldRateHz = kDefaultFieldRateHz;  // the filter's sample rate, fields per second
  std::size_t maxFields = 10'000'000;        // a guard against a typo such as field 1e9: about 46 h of video
};

// Every whole field from the first key to the last (ceil(first) ... floor(last) when keys came
// from times), each DOF interpolated with a not-a-knot cubic spline through the keys (passes
// exactly through keys at whole fields), then, with options.filter, each DOF filtered with
// sosfiltfilt(butterworthLowpass(order, cornerHz, fieldRateHz)).
// Throws an Input error when the keys span no whole field or more than maxFields, when the
// filter options are out of range, or when filtering and the sequence has no more fields than
// the filter's pad length (18 for order 5): then add keys, lower the order or turn filtering off.
DofSequence denseDofSequence(const DofSequence& keys, const SequenceOptions& options = {});

}  // namespace bodymodel::tracking
