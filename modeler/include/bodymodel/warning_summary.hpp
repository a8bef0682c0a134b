#pragma once
// Warnings summarised for people and for files: a few dozen are listed one by one; beyond that
// they are counted by kind, with the first lines of each kind, so that a session with a
// warning on every one of its points (a 10-million-point curve) still gives a report of a few
// lines instead of one line per point.
//
// A warning's kind is its message with every quoted name ('dorsal') and every number masked,
// so "duplicate point in 'dorsal' removed (repeats line 12)" and the same about another curve
// and line are one kind: "duplicate point in '…' removed (repeats line #)".
#include <cstddef>
#include <string>
#include <vector>

#include "bodymodel/error.hpp"

namespace bodymodel {

struct WarningSummaryOptions {
  std::size_t listAllUpTo = 30;     // this many warnings or fewer are listed one by one
  std::size_t firstOfEachKind = 5;  // beyond that: the first lines of each kind
};

struct WarningKindCount {
  std::string kind;                // the masked message
  std::size_t count = 0;
  std::vector<std::string> first;  // the first warnings of this kind, "file:line: message"
};

struct WarningSummary {
  std::size_t total = 0;
  bool complete = true;               // every warning is in `listed`
  std::vector<std::string> listed;    // complete: all; otherwise the first of each kind, in order
  std::vector<WarningKindCount> kinds;  // in the order each kind first appears
};

std::string warningKind(const Warning& warning);
WarningSummary summariseWarnings(const Warnings& warnings, const WarningSummaryOptions& options = {});

// The summary as terminal lines: each warning as "warning: file:line: message" when complete;
// otherwise one line of counts, then per kind "N x KIND" and its first warnings.
std::vector<std::string> warningReport(const WarningSummary& summary);

}  // namespace bodymodel
