#include "core/stop_request.hpp"

#include <atomic>

namespace packbed {
namespace {

std::atomic<int> deferrals{0};
std::atomic<bool> requested{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "read from a signal handler");

}  // namespace

StopDeferral::StopDeferral() {
  requested = false;
  ++deferrals;
}

StopDeferral::~StopDeferral() { --deferrals; }

bool stop_requested() { return requested.load(std::memory_order_relaxed); }
void request_stop() { requested = true; }
bool stop_deferred() { return deferrals.load() > 0; }

}  // namespace packbed
