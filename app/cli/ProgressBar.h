#pragma once

#include <bimesh/core/Progress.h>

#include <mutex>
#include <string>

// Draws a progress bar on stderr when it is a terminal; silent otherwise.
class TerminalProgress {
public:
  explicit TerminalProgress(bimesh::ProgressSink& sink, bool enabled = true);
  ~TerminalProgress();
  // Clears the bar (before printing results or errors).
  void finish();

private:
  void draw(double fraction, const std::string& message);
  bimesh::ProgressSink& sink_;
  bool tty_;
  bool drawn_ = false;
  std::mutex mutex_;
};
