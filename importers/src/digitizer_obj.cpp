// OBJ polylines: 'v' vertices joined by 'l' statements, named by 'o' / 'g'.
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/importers/digitizer.hpp"
#include "digitizer_parse.hpp"

namespace bodymodel {
namespace {

using detail::isBlankChar;

std::string_view nextWord(std::string_view line, std::size_t& pos) {
  while (pos < line.size() && isBlankChar(line[pos])) ++pos;
  const std::size_t start = pos;
  while (pos < line.size() && !isBlankChar(line[pos])) ++pos;
  return line.substr(start, pos - start);
}

// A statement without its trailing "# comment".
std::string_view withoutComment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

struct PendingCurve {
  std::string name;
  std::size_t labelLine = 0;  // the 'o'/'g' line; 0 when unnamed
  std::vector<long long> indices;        // 1-based absolute vertex indices
  std::vector<std::size_t> indexLines;   // the 'l' line of each index, for range errors
};

}  // namespace

DigitizedSession readObjPolylines(std::istream& in, const std::string& sourceName, const ImportOptions& options) {
  const std::string bytes = detail::readWholeStream(in, sourceName);
  detail::requireNoNulBytes(bytes, sourceName);
  detail::LineReader lines(detail::skipByteOrderMark(bytes));

  std::vector<DigitizedPoint> vertices;
  {
    // One cheap pass to count 'v' lines: growing a vector of a million points by doubling
    // costs more than parsing them.
    std::size_t count = bytes.rfind("v ", 0) == 0 ? 1 : 0;
    for (std::size_t at = bytes.find("\nv"); at != std::string::npos; at = bytes.find("\nv", at + 2)) ++count;
    vertices.reserve(count);
  }
  std::vector<PendingCurve> curves;
  std::string currentName;
  detail::LabelDecoder labels;
  std::size_t currentNameLine = 0;
  long long lastCurveOfName = -1;  // curve the next 'l' may continue; -1 after 'o'/'g'

  std::string_view line;
  while (lines.next(line)) {
    const std::size_t lineNumber = lines.lineNumber();
    const SourceLocation where{sourceName, lineNumber, 0};
    std::size_t pos = 0;
    const std::string_view keyword = nextWord(line, pos);
    if (keyword.empty() || keyword.front() == '#') continue;

    if (keyword == "v") {
      const std::string_view rest = withoutComment(line.substr(pos));
      std::size_t p = 0;
      double values[3] = {0, 0, 0};
      int count = 0;
      for (std::string_view word = nextWord(rest, p); !word.empty(); word = nextWord(rest, p)) {
        double value = 0;
        if (!detail::parseNumber(word, value))
          throwInputError(where, "expected a number in 'v x y z', found " + detail::quoted(word));
        if (count < 3) values[count] = value;
        ++count;
      }
      // 4 = x y z w, 6/7 = with a colour; the extra numbers are not coordinates.
      if (count != 3 && count != 4 && count != 6 && count != 7)
        throwInputError(where, "expected 'v x y z' (3 numbers, optionally w or r g b), found " +
                                   std::to_string(count) + " numbers");
      vertices.push_back(detail::makePoint(values, false, options, where));
    } else if (keyword == "o" || keyword == "g") {
      const std::string name = labels.decode(detail::trim(line.substr(pos)), where);
      currentName = name;
      currentNameLine = name.empty() ? 0 : lineNumber;
      lastCurveOfName = -1;
    } else if (keyword == "l") {
      const std::string_view rest = withoutComment(line.substr(pos));
      std::vector<long long> indices;
      std::size_t p = 0;
      for (std::string_view word = nextWord(rest, p); !word.empty(); word = nextWord(rest, p)) {
        const std::string_view number = word.substr(0, word.find('/'));  // "v/vt" -> v
        long long index = 0;
        const auto result = std::from_chars(number.data(), number.data() + number.size(), index);
        if (result.ec != std::errc() || result.ptr != number.data() + number.size())
          throwInputError(where, "expected a vertex index in 'l i j ...', found " + detail::quoted(word));
        if (index == 0) throwInputError(where, "vertex index 0 is out of range; OBJ indices start at 1");
        if (index < 0) {
          const long long absolute = static_cast<long long>(vertices.size()) + index + 1;
          if (absolute < 1)
            throwInputError(where, "vertex index " + std::to_string(index) + " is out of range: only " +
                                       std::to_string(vertices.size()) + " vertices precede this line");
          index = absolute;
        }
        indices.push_back(index);
      }
      if (indices.size() < 2)
        throwInputError(where, "expected at least 2 vertex indices in 'l i j ...', found " +
                                   std::to_string(indices.size()));
      // Continue the previous polyline of this name when this one starts where it ended.
      if (lastCurveOfName >= 0 && curves[static_cast<std::size_t>(lastCurveOfName)].indices.back() == indices.front()) {
        PendingCurve& curve = curves[static_cast<std::size_t>(lastCurveOfName)];
        curve.indices.insert(curve.indices.end(), indices.begin() + 1, indices.end());
        curve.indexLines.insert(curve.indexLines.end(), indices.size() - 1, lineNumber);
      } else {
        PendingCurve& curve = curves.emplace_back();
        curve.name = currentName;
        curve.labelLine = currentNameLine;
        curve.indices = std::move(indices);
        curve.indexLines.assign(curve.indices.size(), lineNumber);
        lastCurveOfName = static_cast<long long>(curves.size()) - 1;
      }
    }
    // Other statements (vt, vn, f, p, s, usemtl, mtllib, ...) say nothing about curves.
  }

  if (curves.empty())
    throwInputError(SourceLocation{sourceName, lines.lineNumber() == 0 ? 1 : lines.lineNumber(), 0},
                    "no points: no polylines; expected 'v x y z' vertices joined by 'l i j ...' statements");

  DigitizedSession session;
  session.curves.reserve(curves.size());
  for (const PendingCurve& pending : curves) {
    DigitizedCurve& curve = session.curves.emplace_back();
    curve.name = pending.name;
    curve.role = roleFromName(curve.name);
    curve.points.reserve(pending.indices.size());
    for (std::size_t n = 0; n < pending.indices.size(); ++n) {
      const long long index = pending.indices[n];
      if (index > static_cast<long long>(vertices.size()))
        throwInputError(SourceLocation{sourceName, pending.indexLines[n], 0},
                        "vertex index " + std::to_string(index) + " is out of range: the file has " +
                            std::to_string(vertices.size()) + " vertices");
      curve.points.push_back(vertices[static_cast<std::size_t>(index - 1)]);
    }
    curve.source = pending.labelLine != 0 ? SourceLocation{sourceName, pending.labelLine, 0}
                                          : curve.points.front().source;
  }
  labels.addWarning(session.warnings);
  return session;
}

}  // namespace bodymodel
