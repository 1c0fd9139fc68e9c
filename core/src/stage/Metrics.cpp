#include <bimesh/stage/Metrics.h>

namespace bimesh {

void Metrics::put(std::string key, MetricValue value) {
  for (Metric& m : items_) {
    if (m.key == key) {
      m.value = std::move(value);
      return;
    }
  }
  items_.push_back({std::move(key), std::move(value)});
}

void Metrics::merge(const std::string& prefix, const Metrics& other) {
  for (const Metric& m : other.items_) put(prefix.empty() ? m.key : prefix + "." + m.key, m.value);
}

const MetricValue* Metrics::find(std::string_view key) const {
  for (const Metric& m : items_)
    if (m.key == key) return &m.value;
  return nullptr;
}

double Metrics::number(std::string_view key, double fallback) const {
  const MetricValue* v = find(key);
  if (!v) return fallback;
  if (auto d = std::get_if<double>(v)) return *d;
  if (auto i = std::get_if<std::int64_t>(v)) return double(*i);
  if (auto b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
  return fallback;
}

}  // namespace bimesh
