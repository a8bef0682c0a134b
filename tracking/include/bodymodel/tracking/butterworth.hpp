#pragma once
// Butterworth low-pass filters in second-order sections, and zero-phase filtering, written to
// give what scipy.signal computes:
//   butterworthLowpass(N, f, rate)  = butter(N, f, fs=rate, output='sos')
//   sosfiltZi(sos)                  = sosfilt_zi(sos)
//   sosfilt(sos, x, zi)             = sosfilt(sos, x, zi=zi)
//   sosfiltfilt(sos, x)             = sosfiltfilt(sos, x) with padtype='odd' and the default padlen
#include <Eigen/Core>

namespace bodymodel::tracking {

// One row per section: b0 b1 b2 a0 a1 a2, with a0 = 1.
using SosMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
// The two delay states of each section (direct form II transposed).
using SosState = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

// The largest order designed; far above any smoothing use.
inline constexpr int kMaxButterworthOrder = 64;

// A digital Butterworth low-pass of `order` (1..kMaxButterworthOrder) with its -3 dB corner at
// `cornerHz`, for samples at `sampleRateHz`: 0 < cornerHz < sampleRateHz / 2. ceil(order / 2)
// sections, paired and ordered as scipy's zpk2sos(pairing='nearest'); the gain sits in the first.
// Throws an Input error for an order or corner out of range.
SosMatrix butterworthLowpass(int order, double cornerHz, double sampleRateHz);

// The initial states for a step response's steady state: filtering a constant c from states
// c * sosfiltZi(sos) gives c * (gain at 0 Hz) from the first sample on.
SosState sosfiltZi(const SosMatrix& sos);

// Filters `x` through the sections in turn, starting from and updating `state`.
Eigen::VectorXd sosfilt(const SosMatrix& sos, const Eigen::VectorXd& x, SosState& state);

// scipy's default pad length for sosfiltfilt: 3 * (2 * sections + 1 - the number of sections
// with b2 = 0 or a2 = 0, whichever is smaller). 18 for order 5.
Eigen::Index sosfiltfiltPadLength(const SosMatrix& sos);

// Zero-phase filtering: forward, then backward, over `x` extended at both ends by its odd
// reflection (2 x[0] - x[k]) of sosfiltfiltPadLength samples, each pass from sosfiltZi states
// scaled by its first sample. The filter's gain is squared and its phase cancels.
// Throws an Input error, as scipy raises, when x has no more samples than the pad length.
Eigen::VectorXd sosfiltfilt(const SosMatrix& sos, const Eigen::VectorXd& x);

}  // namespace bodymodel::tracking
