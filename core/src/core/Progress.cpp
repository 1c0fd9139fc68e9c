#include <bimesh/core/Error.h>
#include <bimesh/core/Progress.h>

#include <algorithm>
#include <chrono>

namespace bimesh {
namespace {
long long nowMs() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::string ProgressSink::message() const {
  std::lock_guard lock(mutex_);
  return message_;
}

void ProgressSink::update(double fraction, std::string_view message) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  double current = fraction_.load(std::memory_order_relaxed);
  while (fraction > current &&
         !fraction_.compare_exchange_weak(current, fraction, std::memory_order_relaxed)) {
  }
  // Listeners must not be called concurrently; a busy lock means someone is reporting right now.
  std::unique_lock lock(mutex_, std::defer_lock);
  const bool messageChanged = !message.empty();
  if (messageChanged) {
    lock.lock();
  } else if (!lock.try_lock()) {
    return;
  }
  if (messageChanged) message_.assign(message);
  if (!listener_) return;
  const long long now = nowMs();
  const double shown = fraction_.load(std::memory_order_relaxed);
  if (!messageChanged && shown < 1.0 && now - lastNotifyMs_ < 50) return;
  lastNotifyMs_ = now;
  listener_(shown, message_);
}

void ProgressSink::setListener(Listener listener) {
  std::lock_guard lock(mutex_);
  listener_ = std::move(listener);
}

void ProgressSink::reset() {
  std::lock_guard lock(mutex_);
  cancel_.store(false);
  fraction_.store(0.0);
  message_.clear();
  lastNotifyMs_ = -1000000;
}

void Progress::report(double fraction, std::string_view message) const {
  fraction = std::clamp(fraction, 0.0, 1.0);
  sink_->update(begin_ + (end_ - begin_) * fraction, message);
}

void Progress::throwIfCancelled() const {
  if (sink_->cancelRequested()) throw Cancelled();
}

Progress Progress::subRange(double from, double to) const {
  from = std::clamp(from, 0.0, 1.0);
  to = std::clamp(to, from, 1.0);
  return Progress(*sink_, begin_ + (end_ - begin_) * from, begin_ + (end_ - begin_) * to);
}

}  // namespace bimesh
