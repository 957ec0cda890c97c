#include "app/sweep_grid.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "core/input_error.hpp"
#include "core/joined.hpp"

namespace packbed {
namespace {

int parse_count(const std::string& text, const std::string& key, const std::string& whole) {
  if (text.empty() || text.size() > 6 ||
      !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
    throw InputError(key, "'" + whole + "' is not a count list: use a range like 0..7, a list like 0,4,8,16, or both (0..3,8)");
  return std::stoi(text);
}

}  // namespace

std::vector<int> parse_count_set(const std::string& text, const std::string& key) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  if (text.empty() || text.back() == ',') parse_count("", key, text);
  while (std::getline(in, item, ',')) {
    const std::size_t dots = item.find("..");
    if (dots == std::string::npos) {
      values.push_back(parse_count(item, key, text));
      continue;
    }
    const int lo = parse_count(item.substr(0, dots), key, text), hi = parse_count(item.substr(dots + 2), key, text);
    if (lo > hi) throw InputError(key, "range '" + item + "' runs backwards (write " + std::to_string(hi) + ".." + std::to_string(lo) + ")");
    for (int v = lo; v <= hi; ++v) values.push_back(v);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<std::string> parse_method_list(const std::string& text, const std::string& key,
                                           const std::vector<std::string>& allowed) {
  const std::string valid = joined(allowed);
  std::vector<std::string> methods;
  std::stringstream in(text);
  std::string item;
  if (text.empty() || text.back() == ',') throw InputError(key, "give one of " + valid + " or a comma list of them");
  while (std::getline(in, item, ',')) {
    if (std::find(allowed.begin(), allowed.end(), item) == allowed.end())
      throw InputError(key, "unknown method '" + item + "' (valid: " + valid + ")");
    if (std::find(methods.begin(), methods.end(), item) != methods.end())
      throw InputError(key, "method '" + item + "' given twice");
    methods.push_back(item);
  }
  return methods;
}

std::vector<SweepJob> sweep_jobs(const std::vector<std::optional<int>>& inserts,
                                 const std::vector<std::optional<int>>& plates,
                                 const std::vector<std::string>& methods) {
  std::vector<SweepJob> jobs;
  for (const std::optional<int>& i : inserts)
    for (const std::optional<int>& p : plates)
      for (const std::string& m : methods) jobs.push_back({i, p, m});
  return jobs;
}

std::string job_key(const SweepJob& job) {
  return "i" + (job.inserts ? std::to_string(*job.inserts) : std::string("-")) + "_p" +
         (job.plates ? std::to_string(*job.plates) : std::string("-")) + "_" + job.method;
}

}  // namespace packbed
