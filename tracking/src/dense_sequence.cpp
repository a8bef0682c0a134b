// denseDofSequence: interpolate the keys at every whole field, then low-pass each DOF.
#include "bodymodel/tracking/dense_sequence.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/butterworth.hpp"
#include "bodymodel/tracking/cubic_spline.hpp"

namespace bodymodel::tracking {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

DofSequence denseDofSequence(const DofSequence& keys, const SequenceOptions& options) {
  if (keys.fields.size() != static_cast<std::size_t>(keys.dof.rows()))
    throwInputError(SourceLocation{}, "a DOF sequence needs one field number per row: " +
                                          std::to_string(keys.fields.size()) + " fields, " +
                                          std::to_string(keys.dof.rows()) + " rows");
  if (keys.fields.size() < 2)
    throwInputError(SourceLocation{}, "a DOF sequence needs at least 2 key fields to interpolate between");
  // Built first: it checks the keys (finite, strictly increasing).
  const CubicSpline spline(keys.fields, keys.dof);

  const double first = std::ceil(keys.fields.front());
  const double last = std::floor(keys.fields.back());
  if (last < first)
    throwInputError(SourceLocation{}, "the keys (fields " + number(keys.fields.front()) + " to " +
                                          number(keys.fields.back()) + ") span no whole field");
  const double count = last - first + 1;
  if (count > static_cast<double>(options.maxFields))
    throwInputError(SourceLocation{}, "the keys span " + number(count) + " fields (" + number(first) + " to " +
                                          number(last) + "), more than the limit of " +
                                          std::to_string(options.maxFields));

  DofSequence dense;
  dense.fields.resize(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < dense.fields.size(); ++i) dense.fields[i] = first + static_cast<double>(i);
  dense.dof = spline.evaluate(dense.fields);
  if (!options.filter) return dense;

  const SosMatrix sos = butterworthLowpass(options.order, options.cornerHz, options.fieldRateHz);
  const Eigen::Index pad = sosfiltfiltPadLength(sos);
  if (dense.dof.rows() <= pad)
    throwInputError(SourceLocation{}, "the sequence has " + std::to_string(dense.dof.rows()) +
                                          " fields; the zero-phase filter of order " + std::to_string(options.order) +
                                          " needs more than " + std::to_string(pad) +
                                          " (its pad length): add keys, lower the order or turn filtering off");
  for (Eigen::Index d = 0; d < dense.dof.cols(); ++d) dense.dof.col(d) = sosfiltfilt(sos, dense.dof.col(d));
  return dense;
}

}  // namespace bodymodel::tracking
