// Warning summaries (see warning_summary.hpp).
#include "bodymodel/warning_summary.hpp"

#include <fmt/format.h>

#include <cctype>
#include <unordered_map>

namespace bodymodel {

std::string warningKind(const Warning& warning) {
  const std::string& m = warning.message;
  std::string kind;
  kind.reserve(m.size());
  for (std::size_t i = 0; i < m.size();) {
    const auto c = static_cast<unsigned char>(m[i]);
    if (c == '\'') {  // a quoted name: up to the closing quote, or kept as it is without one
      const std::size_t close = m.find('\'', i + 1);
      if (close != std::string::npos) {
        kind += "'…'";
        i = close + 1;
        continue;
      }
    }
    const bool signedNumber = (c == '-' || c == '+') && i + 1 < m.size() && std::isdigit(static_cast<unsigned char>(m[i + 1])) &&
                              (i == 0 || !std::isalnum(static_cast<unsigned char>(m[i - 1])));
    if (std::isdigit(c) || signedNumber) {  // a number, with its sign and decimals
      i += signedNumber ? 1 : 0;
      while (i < m.size() && (std::isdigit(static_cast<unsigned char>(m[i])) ||
                              (m[i] == '.' && i + 1 < m.size() && std::isdigit(static_cast<unsigned char>(m[i + 1])))))
        ++i;
      kind += '#';
      continue;
    }
    kind += m[i++];
  }
  return kind;
}

WarningSummary summariseWarnings(const Warnings& warnings, const WarningSummaryOptions& options) {
  WarningSummary s;
  s.total = warnings.size();
  s.complete = warnings.size() <= options.listAllUpTo;
  std::unordered_map<std::string, std::size_t> index;
  for (const Warning& w : warnings) {
    const auto [at, added] = index.try_emplace(warningKind(w), s.kinds.size());
    if (added) s.kinds.push_back({at->first, 0, {}});
    WarningKindCount& kind = s.kinds[at->second];
    ++kind.count;
    if (s.complete) {
      s.listed.push_back(w.str());
    } else if (kind.first.size() < options.firstOfEachKind) {
      kind.first.push_back(w.str());
      s.listed.push_back(kind.first.back());
    }
  }
  return s;
}

std::vector<std::string> warningReport(const WarningSummary& s) {
  std::vector<std::string> lines;
  if (s.complete) {
    for (const std::string& w : s.listed) lines.push_back("warning: " + w);
    return lines;
  }
  lines.push_back(fmt::format("{} warnings of {} kind(s); the first of each kind:", s.total, s.kinds.size()));
  for (const WarningKindCount& k : s.kinds) {
    lines.push_back(fmt::format("  {} x {}", k.count, k.kind));
    for (const std::string& w : k.first) lines.push_back("    warning: " + w);
    if (k.count > k.first.size()) lines.push_back(fmt::format("    ... and {} more of this kind", k.count - k.first.size()));
  }
  return lines;
}

}  // namespace bodymodel
