#pragma once
// Measured results of a stage (counts, angles, histograms), kept in the order they were set.
// Keys are dotted paths ("tets.min_dihedral"); JSON output nests them.

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace bimesh {

using MetricValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                 std::vector<std::int64_t>>;

struct Metric {
  std::string key;
  MetricValue value;
};

class Metrics {
public:
  void put(std::string key, MetricValue value);
  // Any number, bool, text or vector of numbers; integers are stored as int64.
  template <class T>
  void set(std::string key, T value) {
    if constexpr (std::is_same_v<T, bool>) put(std::move(key), MetricValue(value));
    else if constexpr (std::is_integral_v<T>) put(std::move(key), MetricValue(std::int64_t(value)));
    else if constexpr (std::is_floating_point_v<T>) put(std::move(key), MetricValue(double(value)));
    else if constexpr (std::is_convertible_v<T, std::string>) put(std::move(key), MetricValue(std::string(value)));
    else put(std::move(key), MetricValue(std::move(value)));
  }
  // Adds every metric of `other` with `prefix` + "." in front of its key.
  void merge(const std::string& prefix, const Metrics& other);

  const MetricValue* find(std::string_view key) const;
  // The number under `key` (bool and integers converted), or `fallback`.
  double number(std::string_view key, double fallback = 0.0) const;
  const std::vector<Metric>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

private:
  std::vector<Metric> items_;
};

}  // namespace bimesh
