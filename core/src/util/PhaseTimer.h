#pragma once
// Wall time of a stage's phases, recorded as "seconds.<phase>" metrics.

#include <bimesh/stage/Metrics.h>

#include <chrono>
#include <string>

namespace bimesh::util {

class PhaseTimer {
public:
  explicit PhaseTimer(Metrics& metrics) : metrics_(metrics), start_(std::chrono::steady_clock::now()) {}

  // Records the time since the last lap (or the start) under the phase's name and returns it.
  double lap(const std::string& phase) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    metrics_.set("seconds." + phase, seconds);
    start_ = now;
    return seconds;
  }

private:
  Metrics& metrics_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bimesh::util
