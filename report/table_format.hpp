#pragma once
// Number formatting, CSV fields and text tables for the compare and sweep tables.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace packbed {

// printf-style formatting of one number: fmt("%.4f", v).
std::string fmt(const char* format, double v);
// 17 significant digits, so a CSV reproduces the doubles exactly; empty for NaN, infinity or no value.
std::string exact(double v);
std::string exact(const std::optional<double>& v);

// A CSV field: quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& s);

// Rows of cells shared by the Markdown and the terminal rendering.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  bool first_column_left = false;  // a name column; every other column is right-aligned
};

// A Markdown table (alignment row from first_column_left).
void write_markdown(std::ostream& out, const TextTable& table);
// Columns padded to their widest cell (UTF-8 aware, so "±" keeps the alignment), a rule under the header.
void write_text(std::ostream& out, const TextTable& table);

}  // namespace packbed
