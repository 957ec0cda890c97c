#include "porosity/laguerre.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/rng.hpp"

namespace packbed::porosity {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb0 = CGAL::Regular_triangulation_vertex_base_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::int32_t, K, Vb0>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using RT = CGAL::Regular_triangulation_3<K, Tds>;
using WPoint = K::Weighted_point_3;
using Point = K::Point_3;

Vec3 vec(const Point& p) { return Vec3(p.x(), p.y(), p.z()); }

}  // namespace

LaguerreResult laguerre_analysis(const Packing& packing, const std::vector<std::int32_t>& particles,
                                 const std::vector<std::int32_t>& references, double pore_z_min, double pore_z_max,
                                 const std::function<int(const Vec3&)>& region_of,
                                 const std::function<double(const Vec3&)>& wall_distance, int clip_points,
                                 std::uint64_t seed) {
  LaguerreResult out;
  const std::size_t nr = references.size();
  out.cell_volume.assign(nr, 0.0);
  out.local_packing_fraction.assign(nr, 0.0);
  out.clipped.assign(nr, 0);
  if (particles.size() < 5) return out;

  std::vector<std::pair<WPoint, std::int32_t>> input;
  input.reserve(particles.size());
  double r_max = 0.0;
  for (std::int32_t i : particles) {
    const Vec3 c = packing.centres.col(i);
    const double r = packing.radii[i];
    r_max = std::max(r_max, r);
    input.push_back({WPoint(Point(c.x(), c.y(), c.z()), r * r), i});
  }
  RT rt;
  rt.insert(input.begin(), input.end());
  if (rt.dimension() < 3) {  // centres on a plane or a line: no bounded cell, reported as clipped
    out.clipped.assign(nr, 1);
    return out;
  }
  std::vector<RT::Vertex_handle> vertex_of(packing.size());
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) vertex_of[static_cast<std::size_t>(v->info())] = v;
  const double margin = 0.2 * r_max;

  std::vector<RT::Cell_handle> cells;
  std::vector<RT::Edge> edges;
  std::vector<RT::Vertex_handle> adjacent;
  for (std::size_t a = 0; a < nr; ++a) {
    const std::int32_t i = references[a];
    const RT::Vertex_handle v = vertex_of[static_cast<std::size_t>(i)];
    const double r = packing.radii[i];
    const double sphere = 4.0 / 3.0 * M_PI * r * r * r;
    if (v == RT::Vertex_handle()) {
      ++out.hidden;
      out.clipped[a] = 1;
      continue;
    }
    const Vec3 xv = packing.centres.col(i);
    const int home = region_of(xv);
    cells.clear();
    rt.incident_cells(v, std::back_inserter(cells));
    bool closed = home >= 0, open = false;
    double reach = 0.0;
    for (const RT::Cell_handle& c : cells) {
      if (rt.is_infinite(c)) {
        closed = false;
        open = true;
        continue;
      }
      const Vec3 p = vec(rt.dual(c));
      reach = std::max(reach, (p - xv).norm());
      if (closed && (region_of(p) != home || wall_distance(p) < margin)) closed = false;
    }
    double volume = 0.0;
    if (closed) {
      edges.clear();
      rt.finite_incident_edges(v, std::back_inserter(edges));
      for (const RT::Edge& e : edges) {
        const RT::Vertex_handle w = e.first->vertex(e.second) == v ? e.first->vertex(e.third) : e.first->vertex(e.second);
        const Vec3 dir = (vec(rt.point(w).point()) - xv).normalized();
        std::vector<Vec3> poly;
        RT::Cell_circulator cc = rt.incident_cells(e), done = cc;
        do {
          poly.push_back(vec(rt.dual(cc)));
          ++cc;
        } while (cc != done);
        Vec3 area = Vec3::Zero();
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) area += 0.5 * (poly[k] - poly[0]).cross(poly[k + 1] - poly[0]);
        volume += std::fabs(area.dot(dir)) * (poly[0] - xv).dot(dir) / 3.0;
      }
    } else {
      // Clipped: Monte Carlo in the box that holds every dual vertex; a cell open (infinite)
      // towards the outside of the domain gets at least 1.5 radii and at most 3 largest radii.
      adjacent.clear();
      rt.finite_adjacent_vertices(v, std::back_inserter(adjacent));
      const double half = std::min(open ? std::max(reach, 1.5 * r) : reach, 3 * r_max) * (1 + 1e-9);
      Rng rng(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(i));
      int hits = 0;
      for (int q = 0; q < clip_points; ++q) {
        const Vec3 x = xv + Vec3(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
        const double pv = (x - xv).squaredNorm() - r * r;
        bool mine = true;
        for (const RT::Vertex_handle& w : adjacent) {
          const auto& wp = rt.point(w);
          if ((x - vec(wp.point())).squaredNorm() - wp.weight() < pv) {
            mine = false;
            break;
          }
        }
        if (mine && region_of(x) == home) ++hits;
      }
      volume = 8 * half * half * half * hits / clip_points;
      out.clipped[a] = 1;
    }
    out.cell_volume[a] = volume;
    out.local_packing_fraction[a] = volume > 0 ? std::min(1.0, sphere / volume) : 0.0;
  }

  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    const Vec3 p = vec(rt.dual(c));
    if (p.z() < pore_z_min || p.z() > pore_z_max || region_of(p) < 0) continue;
    double gap = INFINITY;
    for (int k = 0; k < 4; ++k) {
      const auto& wp = rt.point(c->vertex(k));
      gap = std::min(gap, (p - vec(wp.point())).norm() - std::sqrt(wp.weight()));
    }
    if (gap > 0) out.pore_diameters.push_back(2 * gap);
  }
  return out;
}

}  // namespace packbed::porosity
