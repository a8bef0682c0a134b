#include "terminal_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace bodymodel::app {

bool progressOnTerminal(bool quiet) { return !quiet && isatty(STDOUT_FILENO) && isatty(STDERR_FILENO); }

TerminalProgress::TerminalProgress(std::FILE* stream, TerminalProgressOptions options)
    : stream_(stream), options_(options), redrawer_([this] { redrawLoop(); }) {}

TerminalProgress::~TerminalProgress() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    clearLocked();
  }
  wake_.notify_all();
  redrawer_.join();
}

void TerminalProgress::stageStarted(std::string_view stage) {
  const std::lock_guard lock(mutex_);
  running_.push_back({std::string(stage), Clock::now(), std::nullopt, false});
}

void TerminalProgress::stageFinished(std::string_view stage, double milliseconds) {
  const std::lock_guard lock(mutex_);
  const auto it = std::find_if(running_.begin(), running_.end(), [&](const Running& r) { return r.stage == stage; });
  if (it == running_.end()) return;
  const bool shown = it->shown;
  running_.erase(it);
  if (!shown) return;
  clearLocked();
  fmt::print(stream_, "{} done in {:.1f} s\n", stage, milliseconds / 1000.0);
  drawLocked();
}

void TerminalProgress::stageProgress(std::string_view stage, double fraction) {
  const std::lock_guard lock(mutex_);
  for (Running& r : running_)
    if (r.stage == stage) r.fraction = std::clamp(fraction, 0.0, 1.0);
}

void TerminalProgress::redrawLoop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, options_.redraw);
    if (!stopping_) drawLocked();
  }
}

void TerminalProgress::drawLocked() {
  const auto now = Clock::now();
  std::string line;
  for (Running& r : running_) {
    const auto elapsed = now - r.start;
    if (elapsed < options_.showAfter) continue;
    r.shown = true;
    line += line.empty() ? "" : "  |  ";
    line += fmt::format("{} {:.1f} s", r.stage, std::chrono::duration<double>(elapsed).count());
    if (r.fraction) line += fmt::format(" ({:.0f} %)", 100.0 * *r.fraction);
  }
  if (line.empty()) return clearLocked();
  // Carriage return and erase-line: the status line is rewritten in place.
  fmt::print(stream_, "\r\x1b[K{} ...", line);
  std::fflush(stream_);
  lineDrawn_ = true;
}

void TerminalProgress::clearLocked() {
  if (!lineDrawn_) return;
  fmt::print(stream_, "\r\x1b[K");
  std::fflush(stream_);
  lineDrawn_ = false;
}

}  // namespace bodymodel::app
