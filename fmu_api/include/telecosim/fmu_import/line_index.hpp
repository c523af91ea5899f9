#pragma once
/// @file
/// Byte offsets (pugixml's offset_debug) to 1-based line numbers, for
/// messages that name the line of an XML element.

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

namespace telecosim::fmu_import {

class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
    }
  }
  [[nodiscard]] std::size_t line_of(std::ptrdiff_t offset) const {
    return static_cast<std::size_t>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                                    newlines_.begin()) +
           1;
  }

 private:
  std::vector<std::ptrdiff_t> newlines_;
};

}  // namespace telecosim::fmu_import
