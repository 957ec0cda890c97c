#pragma once
// A progress bar on stderr for long work.
#include <string>

#include "core/progress.hpp"

namespace packbed {

// Draws "label [#####.....]  42%" on stderr, redrawn at most every 0.2 s, when stderr is a terminal;
// otherwise writes a line "label: 40%" at every 10 % once a second has passed. Silent when the total
// is too small for the work to take a while. Safe to call from threads.
Progress make_progress_bar(const std::string& label, std::int64_t min_total = 2000);

}  // namespace packbed
