#pragma once
// Progress reporting for long work: packers call it, the command line draws it on stderr.
#include <cstdint>
#include <functional>

namespace packbed {

// done out of total units of work (spheres placed, physical time in microseconds, ...).
using Progress = std::function<void(std::int64_t done, std::int64_t total)>;

}  // namespace packbed
