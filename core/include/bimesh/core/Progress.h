#pragma once
// Progress reporting and cancellation for stages.
//
// A host owns one ProgressSink per run and hands a Progress to the stage. Progress is a cheap view
// onto a sub-range [begin, end] of the sink's total, so multi-step algorithms give each step its
// own range with subRange(). Everything here is thread-safe: parallel loops may report and poll.

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

namespace bimesh {

class ProgressSink {
public:
  // Called with the overall fraction in [0, 1] and the current message, from whichever thread
  // reported; throttled to about 20 calls per second, except for message changes and completion.
  using Listener = std::function<void(double fraction, const std::string& message)>;

  ProgressSink() = default;
  explicit ProgressSink(Listener listener) : listener_(std::move(listener)) {}
  ProgressSink(const ProgressSink&) = delete;
  ProgressSink& operator=(const ProgressSink&) = delete;

  void requestCancel() noexcept { cancel_.store(true, std::memory_order_relaxed); }
  bool cancelRequested() const noexcept { return cancel_.load(std::memory_order_relaxed); }
  // The flag itself, for a signal handler (a lock-free atomic store is async-signal-safe).
  std::atomic<bool>& cancelFlag() noexcept { return cancel_; }

  // The overall fraction never goes backwards within a run, even when parallel workers report
  // out of order.
  double fraction() const noexcept { return fraction_.load(std::memory_order_relaxed); }
  std::string message() const;

  void update(double fraction, std::string_view message);
  void setMessage(std::string_view message) { update(fraction(), message); }
  void setListener(Listener listener);
  // Starts a new run: fraction 0, empty message, cancellation cleared.
  void reset();

private:
  std::atomic<bool> cancel_{false};
  std::atomic<double> fraction_{0.0};
  mutable std::mutex mutex_;
  std::string message_;
  Listener listener_;
  long long lastNotifyMs_ = -1000000;
};

class Progress {
public:
  explicit Progress(ProgressSink& sink, double begin = 0.0, double end = 1.0)
      : sink_(&sink), begin_(begin), end_(end) {}

  // Reports the local fraction in [0, 1] of this range; an empty message keeps the current one.
  void report(double fraction, std::string_view message = {}) const;
  // Reports `done` of `total` units of this range.
  void report(std::size_t done, std::size_t total, std::string_view message = {}) const {
    report(total ? double(done) / double(total) : 1.0, message);
  }
  void message(std::string_view message) const { sink_->setMessage(message); }

  bool cancelled() const noexcept { return sink_->cancelRequested(); }
  // Throws bimesh::Cancelled when the host asked to stop; call it between units of work.
  void throwIfCancelled() const;

  // A view onto the local fractions [from, to] of this range.
  Progress subRange(double from, double to) const;

private:
  ProgressSink* sink_;
  double begin_, end_;
};

}  // namespace bimesh
