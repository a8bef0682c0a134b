#pragma once
// B-spline bases: the knot sequences the body model builds and the basis functions on them.
//
// A basis of degree p with n functions lives on a flat (non-decreasing) knot sequence
// t_0 … t_{n+p}. N_i is non-zero on [t_i, t_{i+p+1}); at a t in the span [t_s, t_{s+1}) the p+1
// functions N_{s−p} … N_s are the non-zero ones, and they sum to 1. The body model builds two
// layouts on [0,1] from their distinct knots, the "breaks":
//   - clamped: breaks 0 = b_0 < … < b_m = 1, the two end ones repeated p+1 times, so that a curve
//     starts at its first pole and ends at its last (n = m + p functions);
//   - uniform periodic: n poles on [0,1), breaks j/n, flat sequence t_j = (j − p)/n for
//     j = 0 … n+2p (unclamped); function i acts on pole i mod n, so that the curve closes with
//     continuous derivatives at 0 = 1.
//
// Two evaluators of the same functions: BSplineBasis::nonZero (OpenCASCADE's BSplCLib, what the
// curve and surface fits are computed with) and basisFunctions (The NURBS Book, with first
// derivatives, what the tessellators evaluate with: on BSplCLib the print mesh takes twice the
// CPU time). They agree to rounding (≤ 1e-15), but the fits' outputs are pinned to the first
// one's last bits and the tessellators' speed to the second.
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace bodymodel {

inline constexpr int kMaxBSplineDegree = 25;  // OpenCASCADE's limit (Geom_BSplineSurface::MaxDegree)

// A parameter of a periodic curve or surface direction on [0,1) taken into that range.
inline double wrapPeriodic(double t) { return t - std::floor(t); }

// The breaks 0, 1/spans, …, 1.
std::vector<double> uniformBreaks(int spans);

// `values` sorted, every value less than `tolerance` above the last one kept dropped: how uniform
// breaks, extra knots and sample positions are merged into one increasing sequence.
std::vector<double> sortedDistinct(std::vector<double> values, double tolerance);

// Distinct values of a flat knot sequence within [lo, hi] (values closer than 1e-12·(hi − lo) are
// one), clamped to [lo, hi]: the span boundaries of a curve or surface direction.
std::vector<double> distinctKnots(const std::vector<double>& flat, double lo, double hi);

// One basis of a fit: its layout, flat knots and breaks.
struct BSplineBasis {
  int degree = 3;
  int poles = 0;                  // basis functions (control points)
  bool periodic = false;          // function i acts on pole i mod poles
  std::vector<double> breaks;     // distinct knots, 0 … 1
  std::vector<double> flatKnots;  // the full sequence the functions are evaluated on

  // Clamped on the given breaks (0 and 1 included, increasing): breaks.size() − 1 + degree poles.
  static BSplineBasis clamped(const std::vector<double>& breaks, int degree);
  // Clamped with `poles` functions on uniform breaks (poles − degree spans).
  static BSplineBasis uniformClamped(int poles, int degree);
  // Periodic on [0,1) with `poles` functions on uniform breaks.
  static BSplineBasis uniformPeriodic(int poles, int degree);

  // The pole a basis function acts on (wrapped when periodic).
  int pole(int function) const { return periodic ? ((function % poles) + poles) % poles : function; }
  // The degree+1 non-zero basis values at t (periodic: t in [0,1)); returns the index of the
  // first one's function, unwrapped (pass it through pole()).
  int nonZero(double t, double* values) const;
  // Dense basis matrix: row i holds every function's value at params[i], by pole.
  Eigen::MatrixXd matrix(const std::vector<double>& params) const;
};

// Index s of the span [t_s, t_{s+1}) holding t in a flat sequence of `count` functions of
// `degree`: t below t_degree gives the first span, t at or above t_count the last.
int findSpan(const std::vector<double>& flat, int count, int degree, double t);

// The degree+1 non-zero basis functions N_{span−degree} … N_span at t (span from findSpan) and
// their first derivatives, into N and dN (degree+1 values each; degree ≤ kMaxBSplineDegree).
// The NURBS Book, algorithms A2.2 and A2.3 for one derivative.
void basisFunctions(const std::vector<double>& flat, int degree, int span, double t, double* N, double* dN);

}  // namespace bodymodel
