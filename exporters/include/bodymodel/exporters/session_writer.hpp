#pragma once
// Writes a DigitizedSession as MicroScribe text, the way the MicroScribe utility types it:
// one point per line, tab-separated "x<TAB>y<TAB>z" with a fixed number of decimals, curves
// separated by a label line (the curve's name) or, unlabelled, by a blank line. Coordinates
// are written as they are in the session (no unit conversion). Deterministic: the same
// session and options give the same bytes ("-0.000" is written as "0.000").
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bodymodel/curve.hpp"

namespace bodymodel {

struct SessionTextOptions {
  int decimals = 3;       // digits after the point: 3 for mm, 4 for inches
  bool labelled = true;   // true: a line with the curve's name before its points (and a blank
                          // line between curves); false: only a blank line between curves
  bool writeStylus = false;  // true: 6 numbers per line (x y z i j k)
};

void writeMicroScribeText(const DigitizedSession& session, std::ostream& out, const SessionTextOptions& options = {});
// Throws an Io error naming the path when it cannot be written.
void writeMicroScribeText(const DigitizedSession& session, const std::filesystem::path& path,
                          const SessionTextOptions& options = {});
std::string microScribeText(const DigitizedSession& session, const SessionTextOptions& options = {});

}  // namespace bodymodel
