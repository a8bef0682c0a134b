#include "bodymodel/exporters/session_writer.hpp"

#include <fmt/format.h>

#include <ostream>
#include <sstream>

#include "bodymodel/error.hpp"
#include "bodymodel/text_file.hpp"

namespace bodymodel {
namespace {
std::string number(double value, int decimals) {
  std::string text = fmt::format("{:.{}f}", value, decimals);
  // A value that rounds to zero is written without its sign, so -1e-9 and 1e-9 agree.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}
}  // namespace

void writeMicroScribeText(const DigitizedSession& session, std::ostream& out, const SessionTextOptions& options) {
  if (options.decimals < 0 || options.decimals > 12) throwInputError({}, "session text decimals must be 0..12");
  bool first = true;
  for (const DigitizedCurve& curve : session.curves) {
    if (!first) out << '\n';
    first = false;
    if (options.labelled) {
      // A label must not look like a number line; the curve model names never do.
      out << (curve.name.empty() ? std::string("curve") : curve.name) << '\n';
    }
    for (const DigitizedPoint& p : curve.points) {
      out << number(p.position.x(), options.decimals) << '\t' << number(p.position.y(), options.decimals) << '\t'
          << number(p.position.z(), options.decimals);
      if (options.writeStylus)
        out << '\t' << number(p.stylus.x(), options.decimals) << '\t' << number(p.stylus.y(), options.decimals)
            << '\t' << number(p.stylus.z(), options.decimals);
      out << '\n';
    }
  }
}

void writeMicroScribeText(const DigitizedSession& session, const std::filesystem::path& path,
                          const SessionTextOptions& options) {
  writeTextFile(path, microScribeText(session, options));  // formatted first: no partial file on an input error
}

std::string microScribeText(const DigitizedSession& session, const SessionTextOptions& options) {
  std::ostringstream out;
  writeMicroScribeText(session, out, options);
  return out.str();
}

}  // namespace bodymodel
