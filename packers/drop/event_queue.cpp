#include "packers/drop/event_queue.hpp"

#include <algorithm>
#include <boost/heap/d_ary_heap.hpp>
#include <vector>

namespace packbed::drop {

bool earlier(const Event& a, const Event& b) {
  if (a.s != b.s) return a.s < b.s;
  if (a.kind != b.kind) return a.kind < b.kind;
  return a.obstacle < b.obstacle;
}

struct EventQueue::Impl {
  // Boost heaps are max-heaps under their comparator: "less" must mean "later".
  struct Later {
    bool operator()(const Event& a, const Event& b) const { return earlier(b, a); }
  };
  using Heap = boost::heap::d_ary_heap<Event, boost::heap::arity<4>, boost::heap::compare<Later>>;

  bool reference = false;
  Heap heap;
  std::vector<Event> sorted;  // reference: kept sorted latest-first, so the earliest is at the back
};

EventQueue::EventQueue(bool reference) : impl_(std::make_unique<Impl>()) {
  impl_->reference = reference;
}
EventQueue::~EventQueue() = default;
EventQueue::EventQueue(EventQueue&&) noexcept = default;
EventQueue& EventQueue::operator=(EventQueue&&) noexcept = default;

void EventQueue::push(const Event& e) {
  if (!impl_->reference) {
    impl_->heap.push(e);
    return;
  }
  auto& v = impl_->sorted;
  v.push_back(e);
  std::sort(v.begin(), v.end(), [](const Event& a, const Event& b) { return earlier(b, a); });
}

Event EventQueue::pop() {
  if (!impl_->reference) {
    Event e = impl_->heap.top();
    impl_->heap.pop();
    return e;
  }
  Event e = impl_->sorted.back();
  impl_->sorted.pop_back();
  return e;
}

const Event& EventQueue::top() const {
  return impl_->reference ? impl_->sorted.back() : impl_->heap.top();
}

bool EventQueue::empty() const {
  return impl_->reference ? impl_->sorted.empty() : impl_->heap.empty();
}

std::size_t EventQueue::size() const {
  return impl_->reference ? impl_->sorted.size() : impl_->heap.size();
}

void EventQueue::clear() {
  impl_->heap.clear();
  impl_->sorted.clear();
}

bool EventQueue::is_reference() const { return impl_->reference; }

}  // namespace packbed::drop
