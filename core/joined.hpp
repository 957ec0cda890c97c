#pragma once
// "a, b, c": the lists of valid names that error messages and warnings spell out.
#include <string>
#include <vector>

namespace packbed {

inline std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace packbed
