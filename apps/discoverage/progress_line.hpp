#pragma once
// The progress line of the long-running commands: on a terminal's stderr only, redrawn in place at
// most every 200 ms, and cleared or ended when the work is done.

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace dc::app {

class ProgressLine {
 public:
  /// On when `wanted` (e.g. not --quiet) and stderr is a terminal.
  explicit ProgressLine(bool wanted = true) : on_(wanted && isatty(STDERR_FILENO) != 0) {}

  bool on() const { return on_; }

  /// Whether to redraw now: on, and 200 ms since the last redraw (or construction), or `force`.
  bool due(bool force = false) {
    if (!on_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ <= std::chrono::milliseconds(200)) return false;
    last_ = now;
    return true;
  }

  /// Blanks the line, so that what follows starts at its beginning.
  void clear() const {
    if (on_) std::fprintf(stderr, "\r%70s\r", "");
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace dc::app
