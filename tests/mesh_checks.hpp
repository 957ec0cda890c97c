#pragma once
// Test oracles for triangle meshes, written independently of the production code: closedness and
// orientation on welded vertex positions (as a mesher reading an STL sees them), connected bodies.
#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "geometry/triangle_mesh.hpp"

namespace packbed::testing {

// Vertex ids after welding equal positions (bitwise equal coordinates).
inline std::vector<std::size_t> welded_ids(const TriangleMesh& m) {
  std::map<std::array<double, 3>, std::size_t> id;
  std::vector<std::size_t> out;
  for (const Vec3& v : m.vertices) out.push_back(id.try_emplace({v.x(), v.y(), v.z()}, id.size()).first->second);
  return out;
}

// Closed and consistently oriented: every directed edge occurs once and its reverse once, so each
// undirected edge is shared by exactly two faces that traverse it in opposite directions.
inline bool closed_and_oriented(const TriangleMesh& m) {
  const auto id = welded_ids(m);
  std::map<std::pair<std::size_t, std::size_t>, int> count;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = id[t[k]], b = id[t[(k + 1) % 3]];
      if (a == b) return false;  // degenerate triangle
      ++count[{a, b}];
    }
  for (const auto& [edge, n] : count) {
    auto reverse = count.find({edge.second, edge.first});
    if (n != 1 || reverse == count.end() || reverse->second != 1) return false;
  }
  return !m.triangles.empty();
}

// Connected bodies: triangles joined through shared (welded) vertices.
inline std::size_t components(const TriangleMesh& m) {
  const auto id = welded_ids(m);
  std::vector<std::size_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : m.triangles)
    for (int k = 1; k < 3; ++k) parent[find(id[t[k]])] = find(id[t[0]]);
  std::vector<char> root(m.vertices.size(), 0);
  for (const auto& t : m.triangles) root[find(id[t[0]])] = 1;
  return static_cast<std::size_t>(std::count(root.begin(), root.end(), 1));
}

}  // namespace packbed::testing
