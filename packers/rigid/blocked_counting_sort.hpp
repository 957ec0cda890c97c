#pragma once
// A stable counting sort on threads, for the rigid world's per-step orderings (the solver slots of
// the awake spheres, the solver rows of the contacts).
//
// The items are split into `blocks` runs in order; for_each_item(block, f) calls f(key, item) for
// the items of one run, in order. Each block counts its keys, then the keys' ranges are shared out
// block by block, and each block places its items from its shares: place(item, position) gets the
// item's position in the order by key, ties in item order, whatever the number of blocks.
// key_start gets each key's first position (keys + 1 entries, the last the item count).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace packbed::rigid {

template <class ForEachItem, class Place>
void blocked_counting_sort(int blocks, int keys, std::vector<std::int32_t>& next, std::vector<std::int32_t>& key_start,
                           ForEachItem&& for_each_item, Place&& place) {
  next.assign(static_cast<std::size_t>(blocks) * keys, 0);  // per block and key
  key_start.resize(static_cast<std::size_t>(keys) + 1);
  const auto share = [&](int block, int key) -> std::int32_t& {
    return next[static_cast<std::size_t>(block) * keys + key];
  };
#pragma omp parallel num_threads(blocks)
  {
#pragma omp for schedule(static, 1)
    for (int block = 0; block < blocks; ++block)
      for_each_item(block, [&](int key, std::int32_t) { ++share(block, key); });
#pragma omp single
    {
      std::int32_t position = 0;
      for (int key = 0; key < keys; ++key) {
        key_start[key] = position;
        for (int block = 0; block < blocks; ++block) {
          const std::int32_t count = share(block, key);
          share(block, key) = position;
          position += count;
        }
      }
      key_start[keys] = position;
    }
#pragma omp for schedule(static, 1)
    for (int block = 0; block < blocks; ++block)
      for_each_item(block, [&](int key, std::int32_t item) { place(item, share(block, key)++); });
  }
}

}  // namespace packbed::rigid
