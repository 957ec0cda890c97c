#include "packers/dem/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/point_bins.hpp"
#include "geometry/wall.hpp"

namespace packbed::dem {
namespace {

// Rows [begin, end) of the pair list into local storage.
void pair_rows(const PointBins& bins, const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, double skin,
               int begin, int end, std::vector<std::int32_t>& counts, std::vector<std::int32_t>& partners) {
  const int dx = bins.dims[0], dy = bins.dims[1], dz = bins.dims[2];
  for (int i = begin; i < end; ++i) {
    const int c = bins.cell_of[i];
    const int ci = c % dx, cj = (c / dx) % dy, ck = c / (dx * dy);
    const Eigen::Vector3d xi = x.col(i);
    const double ri = radius[i];
    const std::size_t row_begin = partners.size();
    for (int k = std::max(0, ck - 1); k <= std::min(dz - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(dy - 1, cj + 1); ++j)
        for (int l = std::max(0, ci - 1); l <= std::min(dx - 1, ci + 1); ++l) {
          const int cell = (k * dy + j) * dx + l;
          for (std::int32_t s = bins.start[cell]; s < bins.start[cell + 1]; ++s) {
            const std::int32_t p = bins.sorted[s];
            if (p <= i) continue;
            const double reach = ri + radius[p] + skin;
            if ((x.col(p) - xi).squaredNorm() < reach * reach) partners.push_back(p);
          }
        }
    std::sort(partners.begin() + row_begin, partners.end());
    counts[i] = static_cast<std::int32_t>(partners.size() - row_begin);
  }
}

void assemble(int n, const std::vector<std::int32_t>& counts,
              const std::vector<std::vector<std::int32_t>>& chunks, CompressedRows& out) {
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;
  for (int i = 0; i < n; ++i) out.offsets[i + 1] = out.offsets[i] + counts[i];
  out.partners.clear();
  out.partners.reserve(out.offsets[n]);
  for (const auto& c : chunks) out.partners.insert(out.partners.end(), c.begin(), c.end());
}

}  // namespace

void build_pair_list(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n, double skin,
                     int threads, CompressedRows& out) {
  const double r_max = n > 0 ? radius.head(n).maxCoeff() : 0.0;
  PointBins bins;
  bins.build(x, n, 2 * r_max + skin);
  std::vector<std::int32_t> counts(n, 0);
  threads = std::max(1, std::min(threads, n / 256 + 1));
  std::vector<std::vector<std::int32_t>> chunks(threads);
  // Contiguous row blocks, one per thread, concatenated in thread order: the list does not depend on
  // the thread count.
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int begin = static_cast<int>(static_cast<std::int64_t>(n) * t / nt);
    const int end = static_cast<int>(static_cast<std::int64_t>(n) * (t + 1) / nt);
    chunks[t].reserve(static_cast<std::size_t>(end - begin) * 8);
    pair_rows(bins, x, radius, skin, begin, end, counts, chunks[t]);
  }
  assemble(n, counts, chunks, out);
}

std::vector<std::int32_t> spatial_order(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n,
                                        double skin) {
  const double r_max = n > 0 ? radius.head(n).maxCoeff() : 0.0;
  return cell_order(x, n, 2 * r_max + skin);
}

void incoming_pairs(const CompressedRows& pairs, CompressedRows& out) {
  const int n = pairs.rows();
  out.offsets.assign(n + 1, 0);
  for (const std::int32_t j : pairs.partners) ++out.offsets[j + 1];
  std::partial_sum(out.offsets.begin(), out.offsets.end(), out.offsets.begin());
  out.partners.resize(pairs.partners.size());
  std::vector<std::int32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(pairs.partners.size()); ++k)
    out.partners[fill[pairs.partners[k]]++] = k;
}

void build_pair_list_brute_force(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, int n,
                                 double skin, CompressedRows& out) {
  out.offsets.assign(1, 0);
  out.partners.clear();
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double reach = radius[i] + radius[j] + skin;
      if ((x.col(j) - x.col(i)).squaredNorm() < reach * reach) out.partners.push_back(j);
    }
    out.offsets.push_back(static_cast<std::int32_t>(out.partners.size()));
  }
}

void build_wall_list(const WallSet& walls, const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius,
                     int n, double skin, int threads, CompressedRows& out) {
  std::vector<std::int32_t> counts(n, 0);
  threads = std::max(1, std::min(threads, n / 256 + 1));
  std::vector<std::vector<std::int32_t>> chunks(threads);
  const int wall_count = static_cast<int>(walls.walls.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int begin = static_cast<int>(static_cast<std::int64_t>(n) * t / nt);
    const int end = static_cast<int>(static_cast<std::int64_t>(n) * (t + 1) / nt);
    for (int i = begin; i < end; ++i) {
      const Vec3 xi = x.col(i);
      for (int w = 0; w < wall_count; ++w)
        if (signed_distance(walls.walls[w], xi) < radius[i] + skin) {
          chunks[t].push_back(w);
          ++counts[i];
        }
    }
  }
  assemble(n, counts, chunks, out);
}

}  // namespace packbed::dem
