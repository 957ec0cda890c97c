#pragma once
// A number in a message, a note or a generated file: printf's %g with the given significant digits
// (6 for resolution messages, 4 for packer warnings, 10 for LIGGGHTS decks). The one formatter.
#include <cstdio>
#include <string>

namespace packbed {

inline std::string number_text(double v, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace packbed
