#include "ProgressBar.h"

#include <cstdio>
#include <unistd.h>

TerminalProgress::TerminalProgress(bimesh::ProgressSink& sink, bool enabled)
    : sink_(sink), tty_(enabled && ::isatty(STDERR_FILENO)) {
  if (tty_) sink_.setListener([this](double f, const std::string& m) { draw(f, m); });
}

TerminalProgress::~TerminalProgress() {
  sink_.setListener({});
  finish();
}

void TerminalProgress::draw(double fraction, const std::string& message) {
  std::lock_guard lock(mutex_);
  constexpr int kWidth = 30;
  const int filled = int(fraction * kWidth + 0.5);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r\033[K[%s] %3d%% %.60s", bar, int(fraction * 100 + 0.5), message.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void TerminalProgress::finish() {
  std::lock_guard lock(mutex_);
  if (drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }
}
