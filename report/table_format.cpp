#include "report/table_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace packbed {
namespace {

// Width on a terminal: UTF-8 code points.
std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string pad(const std::string& s, std::size_t width, bool right_align) {
  const std::size_t n = display_width(s);
  if (n >= width) return s;
  return right_align ? std::string(width - n, ' ') + s : s + std::string(width - n, ' ');
}

}  // namespace

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string exact(double v) { return std::isfinite(v) ? fmt("%.17g", v) : std::string(); }
std::string exact(const std::optional<double>& v) { return v ? exact(*v) : std::string(); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_markdown(std::ostream& out, const TextTable& t) {
  out << '|';
  for (const std::string& h : t.header) out << ' ' << h << " |";
  out << "\n|";
  for (std::size_t k = 0; k < t.header.size(); ++k) out << (k == 0 && t.first_column_left ? " --- |" : " ---: |");
  out << '\n';
  for (const auto& row : t.rows) {
    out << '|';
    for (const std::string& c : row) out << ' ' << c << " |";
    out << '\n';
  }
}

void write_text(std::ostream& out, const TextTable& t) {
  std::vector<std::size_t> width(t.header.size(), 0);
  auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size() && k < width.size(); ++k) width[k] = std::max(width[k], display_width(row[k]));
  };
  measure(t.header);
  for (const auto& row : t.rows) measure(row);
  auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size(); ++k)
      out << (k ? "  " : "") << pad(row[k], k < width.size() ? width[k] : 0, k > 0 || !t.first_column_left);
    out << '\n';
  };
  line(t.header);
  std::size_t total = 0;
  for (std::size_t w : width) total += w + 2;
  out << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
  for (const auto& row : t.rows) line(row);
}

}  // namespace packbed
