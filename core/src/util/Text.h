#pragma once
// Small text helpers (internal to the core).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh::util {

std::string_view trim(std::string_view s);
std::string lower(std::string_view s);
bool startsWith(std::string_view s, std::string_view prefix);
bool iequals(std::string_view a, std::string_view b);

// Whole-string parses; false on any trailing garbage, empty input or overflow.
bool parseInt(std::string_view s, std::int64_t& out);
bool parseDouble(std::string_view s, double& out);

// Shortest text that reads back to exactly the same double.
std::string formatDouble(double v);
// Appends formatDouble(v) to out without allocating a temporary.
void appendDouble(std::string& out, double v);

std::string join(const std::vector<std::string>& parts, std::string_view sep);
std::vector<std::string_view> splitWhitespace(std::string_view s);

// The candidate nearest to `word` by edit distance, when it is plausibly a typo.
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace bimesh::util
