#pragma once
// Candidate events of one motion stage, earliest first. The production queue is a Boost.Heap d-ary
// heap (kept out of this header); the reference queue is a sorted vector, trivially correct, and the
// two are tested against each other (DynamO's habit for event sorters). Ties are broken by kind and
// then obstacle index, so the order is total and runs are reproducible.
#include <cstdint>
#include <memory>

namespace packbed::drop {

struct Event {
  enum class Kind : std::uint8_t { contact = 0, stage_end = 1 };
  double s = 0.0;     // path parameter at which the event happens
  Kind kind = Kind::contact;
  std::int32_t obstacle = -1;  // index into the stage's local obstacle list (contact events)
};

// Strict total order: earlier s first, then contact before stage end, then lower obstacle index.
bool earlier(const Event& a, const Event& b);

class EventQueue {
 public:
  explicit EventQueue(bool reference = false);
  ~EventQueue();
  EventQueue(EventQueue&&) noexcept;
  EventQueue& operator=(EventQueue&&) noexcept;

  void push(const Event& e);
  Event pop();  // removes and returns the earliest event; the queue must not be empty
  const Event& top() const;
  bool empty() const;
  std::size_t size() const;
  void clear();
  bool is_reference() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbed::drop
