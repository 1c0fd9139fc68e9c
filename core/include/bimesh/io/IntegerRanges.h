#pragma once
// Integer lists typed by users: "3,5-7" for labels of a segmentation or residue numbers.

#include <string_view>
#include <vector>

namespace bimesh {

// "3,5-7" as {3, 5, 6, 7} (sorted, without repeats; negative numbers allowed: "-2--1"). Throws
// ParamError starting with `what` (the parameter key) when the text is not such a list.
std::vector<int> parseIntegerRanges(std::string_view text, std::string_view what);

}  // namespace bimesh
