#pragma once
// Progress on the terminal: one status line on stderr naming the stages that have run longer
// than `showAfter`, with their elapsed time (and how far they have come, when they can tell);
// a stage that was shown ends with a line of its time. Stages shorter than that print nothing.
// Only for terminals: progressOnTerminal() says whether to use it at all.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bodymodel/body_model.hpp"

namespace bodymodel::app {

struct TerminalProgressOptions {
  std::chrono::milliseconds showAfter{500};  // a stage shorter than this is never shown
  std::chrono::milliseconds redraw{100};     // how often the status line is redrawn
};

// True when progress belongs on the terminal: stdout and stderr are both terminals (a pipe or
// a file gets no progress, so it never mixes into output read by programs) and not --quiet.
bool progressOnTerminal(bool quiet);

class TerminalProgress : public ProgressSink {
 public:
  explicit TerminalProgress(std::FILE* stream = stderr, TerminalProgressOptions options = {});
  // Clears the status line, so that whatever is printed next (a summary, an error) starts clean.
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void stageStarted(std::string_view stage) override;
  void stageFinished(std::string_view stage, double milliseconds) override;
  void stageProgress(std::string_view stage, double fraction) override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Running {
    std::string stage;
    Clock::time_point start;
    std::optional<double> fraction;
    bool shown = false;
  };
  void redrawLoop();
  void drawLocked();   // the status line, from running_
  void clearLocked();  // erases the status line, if one is drawn

  std::FILE* stream_;
  TerminalProgressOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Running> running_;
  bool lineDrawn_ = false;
  bool stopping_ = false;
  std::thread redrawer_;
};

}  // namespace bodymodel::app
