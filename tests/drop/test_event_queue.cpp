// The Boost.Heap event queue against a sorted-vector reference and a plain std::sort.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "core/rng.hpp"
#include "packers/drop/event_queue.hpp"

using namespace packbed;
using namespace packbed::drop;

TEST_CASE("event queue: heap and sorted-vector reference pop the same order", "[unit]") {
  Rng rng(17);
  EventQueue heap(false), ref(true);
  REQUIRE(!heap.is_reference());
  REQUIRE(ref.is_reference());
  std::vector<Event> all;
  for (int round = 0; round < 50; ++round) {
    heap.clear();
    ref.clear();
    all.clear();
    const int n = 1 + static_cast<int>(rng.below(60));
    for (int i = 0; i < n; ++i) {
      Event e;
      e.s = static_cast<double>(rng.below(20)) / 7.0;  // many exact ties
      e.kind = rng.uniform() < 0.2 ? Event::Kind::stage_end : Event::Kind::contact;
      e.obstacle = e.kind == Event::Kind::contact ? static_cast<std::int32_t>(rng.below(30)) : -1;
      heap.push(e);
      ref.push(e);
      all.push_back(e);
    }
    std::sort(all.begin(), all.end(), earlier);
    REQUIRE(heap.size() == all.size());
    for (const Event& want : all) {
      REQUIRE(!heap.empty());
      CHECK(heap.top().s == ref.top().s);
      const Event a = heap.pop(), b = ref.pop();
      CHECK(a.s == want.s);
      CHECK(b.s == want.s);
      CHECK(a.kind == want.kind);
      CHECK(b.kind == want.kind);
      CHECK(a.obstacle == b.obstacle);
    }
    CHECK(heap.empty());
    CHECK(ref.empty());
  }
}

TEST_CASE("event queue: earlier is a strict total order", "[unit]") {
  const Event a{1.0, Event::Kind::contact, 3}, b{1.0, Event::Kind::contact, 4},
      c{1.0, Event::Kind::stage_end, -1}, d{0.5, Event::Kind::stage_end, -1};
  CHECK(earlier(a, b));
  CHECK(!earlier(b, a));
  CHECK(earlier(b, c));  // a contact at the same parameter wins over the end of the stage
  CHECK(earlier(d, a));
  CHECK(!earlier(a, a));
}
