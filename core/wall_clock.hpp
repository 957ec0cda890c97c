#pragma once
// Wall-clock seconds for the timings a report states (pack_s, analyse_s, checkpoint intervals): the
// monotonic clock, so a clock change during a run cannot make a time negative.
#include <chrono>

namespace packbed {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace packbed
