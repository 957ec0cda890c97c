#include "app/progress_bar.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <unistd.h>

namespace packbed {

Progress make_progress_bar(const std::string& label, std::int64_t min_total) {
  struct State {
    std::mutex mutex;
    const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last{};
    bool drawn = false, finished = false;
    int logged_tenths = 0;  // without a terminal: the last 10 % step written as a line
  };
  auto state = std::make_shared<State>();
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  return [state, label, min_total, terminal](std::int64_t done, std::int64_t total) {
    if (total < min_total) return;
    std::lock_guard<std::mutex> lock(state->mutex);
    if (state->finished) return;
    if (!terminal) {
      // A log file (a background run, CI) gets one line per 10 %, not carriage returns, and only
      // once the work has taken a second: a quick run stays quiet.
      const int tenths = total > 0 ? static_cast<int>(10 * done / total) : 10;
      if (tenths <= state->logged_tenths) return;
      if (std::chrono::steady_clock::now() - state->start < std::chrono::seconds(1)) return;
      state->logged_tenths = tenths;
      state->finished = tenths >= 10;
      std::fprintf(stderr, "%s: %d%%\n", label.c_str(), 10 * tenths);
      std::fflush(stderr);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    const bool complete = done >= total;
    if (!complete && state->drawn && now - state->last < std::chrono::milliseconds(200)) return;
    state->last = now;
    state->drawn = true;
    const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
    constexpr int width = 40;
    const int filled = static_cast<int>(fraction * width);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    std::fprintf(stderr, "\r%s [%s] %3d%%", label.c_str(), bar, static_cast<int>(100 * fraction));
    if (complete) {
      std::fputc('\n', stderr);
      state->finished = true;
    }
    std::fflush(stderr);
  };
}

}  // namespace packbed
