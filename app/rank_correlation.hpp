#pragma once
// Spearman's rank correlation: how well a fast method's ranking of designs reproduces the reference's.
#include <optional>
#include <vector>

namespace packbed {

// Ranks 1..n; tied values share the mean of the ranks they occupy (so 1, 2, 2, 3 -> 1, 2.5, 2.5, 4).
std::vector<double> fractional_ranks(const std::vector<double>& values);

// Pearson correlation of the fractional ranks (the tie-correct form of Spearman's rho). Empty when the
// lengths differ, fewer than two pairs are given, or either list is constant (rho undefined).
std::optional<double> spearman_rank_correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace packbed
