#pragma once
// The design grid of `packbed sweep`: insert counts x plate counts x methods, parsed from the command
// line ("0..7", "0,4,8,16", "0..3,8"), each design and method a job with a stable key.
#include <optional>
#include <string>
#include <vector>

namespace packbed {

// Ascending, duplicate-free non-negative integers from "a..b" ranges and comma lists, e.g. "0..3,8".
// Bad text is an InputError on `key`.
std::vector<int> parse_count_set(const std::string& text, const std::string& key);

// Comma list of names from `allowed`, no duplicates (order kept); InputError on `key`.
std::vector<std::string> parse_method_list(const std::string& text, const std::string& key,
                                           const std::vector<std::string>& allowed);

struct SweepJob {
  std::optional<int> inserts, plates;  // empty: the scene's own count
  std::string method;
};

// Row-major over inserts, then plates, then methods: the order of the table and the CSV.
std::vector<SweepJob> sweep_jobs(const std::vector<std::optional<int>>& inserts,
                                 const std::vector<std::optional<int>>& plates,
                                 const std::vector<std::string>& methods);

// "i3_p8_drop"; "i-" / "p-" when the scene's own count is used. A plain file stem.
std::string job_key(const SweepJob& job);

}  // namespace packbed
