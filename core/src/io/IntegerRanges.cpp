#include <bimesh/io/IntegerRanges.h>

#include <bimesh/core/Error.h>

#include "util/Text.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace bimesh {

std::vector<int> parseIntegerRanges(std::string_view text, std::string_view what) {
  auto bad = [&](const std::string& why) {
    return ParamError(std::string(what) + ": '" + std::string(text.substr(0, 60)) + "' " + why + " (write e.g. 3 or 3,5-7)");
  };
  std::vector<int> values;
  std::string_view rest = util::trim(text);
  if (rest.empty()) throw bad("is empty");
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view part = util::trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    const auto dash = part.find('-', 1);  // a leading '-' is a sign
    std::int64_t a, b;
    if (dash == std::string_view::npos) {
      if (!util::parseInt(part, a)) throw bad("holds '" + std::string(part) + "', not an integer");
      b = a;
    } else if (!util::parseInt(util::trim(part.substr(0, dash)), a) || !util::parseInt(util::trim(part.substr(dash + 1)), b)) {
      throw bad("holds '" + std::string(part) + "', not a range");
    }
    if (b < a) throw bad("has the range " + std::string(part) + ", which runs backwards");
    if (a < INT32_MIN || b > INT32_MAX || b - a > 1000000) throw bad("has a range that is too large");
    for (std::int64_t v = a; v <= b; ++v) values.push_back(int(v));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

}  // namespace bimesh
