#pragma once
// A stop the program asks for rather than suffers: while a StopDeferral lives, SIGINT and SIGTERM
// only set stop_requested(), and the long loop that opened it saves its state and ends (a DEM
// checkpoint); outside one they remove the output stages and end the process (install_stage_cleanup).
namespace packbed {

class StopDeferral {
 public:
  StopDeferral();   // clears an earlier request
  ~StopDeferral();
  StopDeferral(const StopDeferral&) = delete;
  StopDeferral& operator=(const StopDeferral&) = delete;
};

bool stop_requested();
// What a deferred signal does; also how a test stops a run at a chosen point.
void request_stop();
// Whether a StopDeferral is alive (read by the signal handler: lock-free atomics only).
bool stop_deferred();

}  // namespace packbed
