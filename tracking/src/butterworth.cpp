// Butterworth design (analog prototype, prewarped bilinear transform, pole-zero pairing into
// sections) and zero-phase filtering, step for step as scipy.signal does them, so that the
// coefficients and outputs agree to rounding (tests/data/tracking/make_reference.py).
#include "bodymodel/tracking/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {
namespace {

using Complex = std::complex<double>;
using Roots = std::vector<Complex>;

bool isReal(Complex z) { return z.imag() == 0.0; }

// scipy's _cplxreal: real roots, and one root (imag > 0) of each conjugate pair, the pair's
// mean; conjugates first (by real part, then |imag|), then the reals.
Roots complexThenReal(Roots z) {
  const double tol = 100 * std::numeric_limits<double>::epsilon();
  std::stable_sort(z.begin(), z.end(), [](Complex a, Complex b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return std::abs(a.imag()) < std::abs(b.imag());
  });
  Roots real, positive, negative;
  for (Complex r : z) {
    if (std::abs(r.imag()) <= tol * std::abs(r)) real.emplace_back(r.real(), 0.0);
    else (r.imag() > 0 ? positive : negative).push_back(r);
  }
  if (positive.size() != negative.size())
    throw Error(ErrorKind::Internal, "Butterworth design: a complex root without its conjugate");
  // Within a run of equal real parts, by |imag|, so that the conjugates line up.
  for (Roots* half : {&positive, &negative}) {
    std::size_t start = 0;
    while (start < half->size()) {
      std::size_t stop = start + 1;
      while (stop < positive.size() &&
             positive[stop].real() - positive[stop - 1].real() <= tol * std::abs(positive[stop - 1]))
        ++stop;
      std::stable_sort(half->begin() + static_cast<std::ptrdiff_t>(start), half->begin() + static_cast<std::ptrdiff_t>(stop),
                       [](Complex a, Complex b) { return std::abs(a.imag()) < std::abs(b.imag()); });
      start = stop;
    }
  }
  Roots out;
  for (std::size_t i = 0; i < positive.size(); ++i) {
    if (std::abs(positive[i] - std::conj(negative[i])) > tol * std::abs(negative[i]))
      throw Error(ErrorKind::Internal, "Butterworth design: a complex root without its conjugate");
    out.push_back((positive[i] + std::conj(negative[i])) / 2.0);
  }
  out.insert(out.end(), real.begin(), real.end());
  return out;
}

// Digital "worst" pole: the one closest to the unit circle (the first of equals).
std::size_t worstIndex(const Roots& p, const std::vector<std::size_t>& among) {
  std::size_t best = among.front();
  for (std::size_t i : among)
    if (std::abs(1.0 - std::abs(p[i])) < std::abs(1.0 - std::abs(p[best]))) best = i;
  return best;
}

enum class Which { Real, Complex, Any };

// Index of the root of `from` nearest to `to` that is real, complex or either.
std::size_t nearestIndex(const Roots& from, Complex to, Which which) {
  std::vector<std::size_t> order(from.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return std::abs(from[a] - to) < std::abs(from[b] - to); });
  for (std::size_t i : order)
    if (which == Which::Any || (which == Which::Real) == isReal(from[i])) return i;
  throw Error(ErrorKind::Internal, "Butterworth design: no root of the kind asked for");
}

Complex take(Roots& roots, std::size_t index) {
  const Complex r = roots[index];
  roots.erase(roots.begin() + static_cast<std::ptrdiff_t>(index));
  return r;
}

// numpy's poly: the monic polynomial with these roots, highest power first (real part).
std::vector<double> poly(const Roots& roots) {
  std::vector<Complex> c{1.0};
  for (Complex r : roots) {
    std::vector<Complex> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i] += c[i];
      next[i + 1] += c[i] * -r;
    }
    c = std::move(next);
  }
  std::vector<double> out;
  for (Complex v : c) out.push_back(v.real());
  return out;
}

// One section from up to two zeros and two poles, right-aligned as scipy's _single_zpksos.
void setSection(SosMatrix& sos, Eigen::Index row, const Roots& zeros, const Roots& poles) {
  const std::vector<double> b = poly(zeros), a = poly(poles);
  sos.row(row).setZero();
  for (std::size_t i = 0; i < b.size(); ++i) sos(row, static_cast<Eigen::Index>(3 - b.size() + i)) = b[i];
  for (std::size_t i = 0; i < a.size(); ++i) sos(row, static_cast<Eigen::Index>(6 - a.size() + i)) = a[i];
}

std::size_t countReal(const Roots& roots) {
  return static_cast<std::size_t>(std::count_if(roots.begin(), roots.end(), isReal));
}

// scipy's zpk2sos(z, p, k, pairing='nearest') for a digital filter: the poles closest to the
// unit circle go into the last section, each with its nearest zeros.
SosMatrix zpk2sosNearest(Roots z, Roots p, double k) {
  if (p.size() < z.size()) p.resize(z.size(), 0.0);
  if (z.size() < p.size()) z.resize(p.size(), 0.0);
  const auto sections = static_cast<Eigen::Index>((p.size() + 1) / 2);
  if (p.size() % 2 == 1) {
    p.emplace_back(0.0);
    z.emplace_back(0.0);
  }
  z = complexThenReal(std::move(z));
  p = complexThenReal(std::move(p));

  SosMatrix sos = SosMatrix::Zero(sections, 6);
  for (Eigen::Index si = sections - 1; si >= 0; --si) {
    std::vector<std::size_t> all(p.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    const Complex p1 = take(p, worstIndex(p, all));
    if (isReal(p1) && countReal(p) == 0) {
      // The last real pole: with its nearest real zero, and a pole and zero at the origin.
      const Complex z1 = take(z, nearestIndex(z, p1, Which::Real));
      setSection(sos, si, {z1, 0.0}, {p1, 0.0});
    } else if (p.size() + 1 == z.size() && !isReal(p1) && countReal(p) == 1 && countReal(z) == 1) {
      // One real pole and one real zero left: this pair must take a complex zero.
      const Complex z1 = take(z, nearestIndex(z, p1, Which::Complex));
      setSection(sos, si, {z1, std::conj(z1)}, {p1, std::conj(p1)});
    } else {
      Complex p2 = std::conj(p1);
      if (isReal(p1)) {
        std::vector<std::size_t> reals;
        for (std::size_t i = 0; i < p.size(); ++i)
          if (isReal(p[i])) reals.push_back(i);
        p2 = take(p, worstIndex(p, reals));
      }
      if (z.empty()) {
        setSection(sos, si, {}, {p1, p2});
      } else {
        const Complex z1 = take(z, nearestIndex(z, p1, Which::Any));
        if (!isReal(z1)) setSection(sos, si, {z1, std::conj(z1)}, {p1, p2});
        else if (z.empty()) setSection(sos, si, {z1}, {p1, p2});
        else setSection(sos, si, {z1, take(z, nearestIndex(z, p1, Which::Real))}, {p1, p2});
      }
    }
  }
  sos.row(0).head<3>() *= k;
  return sos;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

SosMatrix butterworthLowpass(int order, double cornerHz, double sampleRateHz) {
  if (order < 1 || order > kMaxButterworthOrder)
    throwInputError(SourceLocation{}, "the Butterworth order must be 1 to " + std::to_string(kMaxButterworthOrder) +
                                          ", not " + std::to_string(order));
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    throwInputError(SourceLocation{}, "the sample rate must be a positive number, not " + number(sampleRateHz));
  const double wn = 2 * cornerHz / sampleRateHz;  // of the Nyquist frequency
  if (!(wn > 0.0 && wn < 1.0))
    throwInputError(SourceLocation{}, "the filter corner must lie between 0 and half the sample rate (" +
                                          number(sampleRateHz / 2) + " Hz), not " + number(cornerHz) + " Hz");

  // Analog prototype (buttap): poles on the unit circle's left half, the middle one exactly -1.
  Roots poles;
  for (int m = -order + 1; m < order; m += 2) {
    const double angle = std::numbers::pi * m / (2 * order);
    poles.push_back(-Complex(std::cos(angle), std::sin(angle)));
  }
  // Low-pass to the prewarped corner (lp2lp_zpk), with the bilinear transform at fs = 2.
  const double fs2 = 4.0;
  const double warped = fs2 * std::tan(std::numbers::pi * wn / 2.0);
  double gain = std::pow(warped, order);
  Complex denominator = 1.0;
  Roots digitalPoles;
  for (Complex p : poles) {
    const Complex scaled = warped * p;
    digitalPoles.push_back((fs2 + scaled) / (fs2 - scaled));
    denominator *= fs2 - scaled;
  }
  gain *= (1.0 / denominator).real();
  const Roots digitalZeros(static_cast<std::size_t>(order), -1.0);  // the zeros at infinity, at Nyquist
  return zpk2sosNearest(digitalZeros, digitalPoles, gain);
}

SosState sosfiltZi(const SosMatrix& sos) {
  SosState zi(sos.rows(), 2);
  double scale = 1.0;
  for (Eigen::Index s = 0; s < sos.rows(); ++s) {
    const double b0 = sos(s, 0), b1 = sos(s, 1), b2 = sos(s, 2), a1 = sos(s, 4), a2 = sos(s, 5);
    // scipy's lfilter_zi: solve (I - companion(a)^T) zi = b[1:] - a[1:] b0.
    Eigen::Matrix2d iMinusA;
    iMinusA << 1 + a1, -1, a2, 1;
    const Eigen::Vector2d rhs(b1 - a1 * b0, b2 - a2 * b0);
    zi.row(s) = scale * iMinusA.partialPivLu().solve(rhs).transpose();
    // This section's gain at 0 Hz scales the next one's input in the steady state.
    scale *= (b0 + b1 + b2) / (sos(s, 3) + a1 + a2);
  }
  return zi;
}

Eigen::VectorXd sosfilt(const SosMatrix& sos, const Eigen::VectorXd& x, SosState& state) {
  if (state.rows() != sos.rows())
    throw Error(ErrorKind::Internal, "sosfilt: " + std::to_string(state.rows()) + " states for " +
                                         std::to_string(sos.rows()) + " sections");
  Eigen::VectorXd y(x.size());
  for (Eigen::Index n = 0; n < x.size(); ++n) {
    double value = x[n];
    for (Eigen::Index s = 0; s < sos.rows(); ++s) {
      const double out = sos(s, 0) * value + state(s, 0);
      state(s, 0) = sos(s, 1) * value - sos(s, 4) * out + state(s, 1);
      state(s, 1) = sos(s, 2) * value - sos(s, 5) * out;
      value = out;
    }
    y[n] = value;
  }
  return y;
}

Eigen::Index sosfiltfiltPadLength(const SosMatrix& sos) {
  const auto zeroB2 = (sos.col(2).array() == 0.0).count();
  const auto zeroA2 = (sos.col(5).array() == 0.0).count();
  return 3 * (2 * sos.rows() + 1 - std::min(zeroB2, zeroA2));
}

Eigen::VectorXd sosfiltfilt(const SosMatrix& sos, const Eigen::VectorXd& x) {
  const Eigen::Index pad = sosfiltfiltPadLength(sos);
  const Eigen::Index n = x.size();
  if (n <= pad)
    throwInputError(SourceLocation{}, "zero-phase filtering needs more samples than the pad length " +
                                          std::to_string(pad) + " of this filter (" + std::to_string(sos.rows()) +
                                          " sections); got " + std::to_string(n));
  // Odd extension: the signal turned point-symmetrically about each end sample.
  Eigen::VectorXd extended(n + 2 * pad);
  for (Eigen::Index k = 0; k < pad; ++k) {
    extended[k] = 2 * x[0] - x[pad - k];
    extended[pad + n + k] = 2 * x[n - 1] - x[n - 2 - k];
  }
  extended.segment(pad, n) = x;

  const SosState zi = sosfiltZi(sos);
  SosState state = zi * extended[0];
  const Eigen::VectorXd forward = sosfilt(sos, extended, state);
  state = zi * forward[forward.size() - 1];
  const Eigen::VectorXd backward = sosfilt(sos, forward.reverse().eval(), state);
  return backward.reverse().segment(pad, n);
}

}  // namespace bodymodel::tracking
