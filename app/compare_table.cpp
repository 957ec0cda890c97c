#include "app/compare_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "app/pack_run.hpp"

namespace packbed {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string signed_fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", digits, v);
  return buf;
}

// 994x, 12.5x, 0.00171x: three significant digits whatever the size.
std::string speedup_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, v >= 100 ? "%.0fx" : "%.3gx", v);
  return buf;
}

std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// CSV field: quoted when it holds a separator or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const CompareCell* find_cell(const CompareEntry& e, const std::string& name) {
  for (const CompareCell& c : e.cells)
    if (c.name == name) return &c;
  return nullptr;
}

// Width on a terminal: UTF-8 code points, so "±" does not break the alignment.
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

// Rows of strings shared by the Markdown and the terminal table.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

TextTable summary_table(const CompareTable& t) {
  TextTable out;
  out.header = {"method", "particles", "porosity", "error vs " + (t.reference.empty() ? std::string("ref") : t.reference),
                "rel. error", "max cell error", "pack [s]", "analyse [s]", "speed-up"};
  for (const CompareRow& r : t.rows) {
    const CompareEntry& e = r.entry;
    if (!e.ran) {
      out.rows.push_back({e.method, "-", "skipped", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    out.rows.push_back({e.method + (r.is_reference ? " (ref)" : ""), std::to_string(e.particles),
                        fixed(e.porosity_mean, 4) + " ± " + fixed(e.porosity_std, 4),
                        r.is_reference ? "0" : signed_fixed(r.error_abs, 4),
                        r.is_reference ? "0" : signed_fixed(100 * r.error_rel, 2) + " %",
                        r.is_reference ? "0" : fixed(r.max_cell_error_abs, 4), fixed(e.pack_s, 3),
                        fixed(e.analyse_s, 3), r.is_reference ? "1" : speedup_text(r.speedup)});
  }
  return out;
}

TextTable cell_table(const CompareTable& t) {
  TextTable out;
  out.header = {"cell"};
  for (const CompareRow& r : t.rows)
    if (r.entry.ran) out.header.push_back(r.entry.method);
  for (const std::string& name : t.cell_names) {
    std::vector<std::string> row{name};
    for (const CompareRow& r : t.rows) {
      if (!r.entry.ran) continue;
      const CompareCell* c = find_cell(r.entry, name);
      row.push_back(!c ? "-" : c->accessible ? fixed(c->porosity, 4) : "inaccessible");
    }
    out.rows.push_back(row);
  }
  return out;
}

void markdown(std::ostream& out, const TextTable& t) {
  out << '|';
  for (const std::string& h : t.header) out << ' ' << h << " |";
  out << "\n|";
  for (std::size_t k = 0; k < t.header.size(); ++k) out << (k == 0 ? " --- |" : " ---: |");
  out << '\n';
  for (const auto& row : t.rows) {
    out << '|';
    for (const std::string& c : row) out << ' ' << c << " |";
    out << '\n';
  }
}

void text(std::ostream& out, const TextTable& t) {
  std::vector<std::size_t> width(t.header.size(), 0);
  auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size() && k < width.size(); ++k)
      width[k] = std::max(width[k], display_width(row[k]));
  };
  measure(t.header);
  for (const auto& row : t.rows) measure(row);
  auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "  " : "") << pad(row[k], width[k], k > 0);
    out << '\n';
  };
  line(t.header);
  std::size_t total = 0;
  for (std::size_t w : width) total += w + 2;
  out << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
  for (const auto& row : t.rows) line(row);
}

}  // namespace

CompareEntry compare_entry(const PackRun& run) {
  CompareEntry e;
  e.method = run.method;
  e.ran = true;
  e.particles = static_cast<std::int64_t>(run.packing.size());
  e.porosity_mean = run.analysis.bulk_mean;
  e.porosity_std = run.analysis.bulk_std;
  e.pack_s = run.pack_s;
  e.analyse_s = run.analyse_s;
  for (const CellPorosity& c : run.analysis.cells) e.cells.push_back({c.cell.name, c.porosity, c.accessible});
  return e;
}

CompareEntry skipped_entry(const std::string& method, const std::string& note) {
  CompareEntry e;
  e.method = method;
  e.note = note;
  return e;
}

CompareTable make_compare_table(const std::vector<CompareEntry>& entries) {
  CompareTable t;
  const CompareEntry* ref = nullptr;
  for (const CompareEntry& e : entries)
    if (e.ran && e.method == "dem") ref = &e;
  for (const CompareEntry& e : entries)
    if (!ref && e.ran) ref = &e;
  if (ref) {
    t.reference = ref->method;
    for (const CompareCell& c : ref->cells) t.cell_names.push_back(c.name);
  }
  for (const CompareEntry& e : entries) {
    CompareRow r;
    r.entry = e;
    if (ref && e.ran) {
      r.is_reference = &e == ref;
      r.error_abs = e.porosity_mean - ref->porosity_mean;
      r.error_rel = ref->porosity_mean != 0 ? r.error_abs / ref->porosity_mean : 0.0;
      r.speedup = e.pack_s > 0 ? ref->pack_s / e.pack_s : 0.0;
      if (r.is_reference) r.speedup = 1.0;
      for (const CompareCell& c : e.cells) {
        const CompareCell* rc = find_cell(*ref, c.name);
        if (rc && rc->accessible && c.accessible)
          r.max_cell_error_abs = std::max(r.max_cell_error_abs, std::abs(c.porosity - rc->porosity));
      }
    }
    t.rows.push_back(r);
  }
  return t;
}

void write_compare_csv(std::ostream& out, const CompareTable& t) {
  out << "method,status,reference,particles,porosity_mean,porosity_std,error_abs,error_rel,max_cell_error_abs,"
         "pack_s,analyse_s,speedup";
  for (const std::string& name : t.cell_names) out << ',' << csv_field("cell:" + name);
  out << ",note\n";
  for (const CompareRow& r : t.rows) {
    const CompareEntry& e = r.entry;
    out << csv_field(e.method) << ',' << (e.ran ? "ran" : "skipped") << ',' << (r.is_reference ? 1 : 0) << ',';
    if (e.ran) {
      out << e.particles << ',' << exact(e.porosity_mean) << ',' << exact(e.porosity_std) << ','
          << exact(r.error_abs) << ',' << exact(r.error_rel) << ',' << exact(r.max_cell_error_abs) << ','
          << exact(e.pack_s) << ',' << exact(e.analyse_s) << ',' << exact(r.speedup);
      for (const std::string& name : t.cell_names) {
        const CompareCell* c = find_cell(e, name);
        out << ',' << (c && c->accessible ? exact(c->porosity) : "");
      }
    } else {
      out << ",,,,,,,,";
      for (std::size_t k = 0; k < t.cell_names.size(); ++k) out << ',';
    }
    out << ',' << csv_field(e.note) << '\n';
  }
}

void write_compare_markdown(std::ostream& out, const CompareTable& t) {
  out << "## Methods compared (reference: " << (t.reference.empty() ? "none" : t.reference) << ")\n\n";
  markdown(out, summary_table(t));
  out << "\nPorosity: mean ± sample std over the control windows. Error: method minus reference "
         "(bulk); max cell error: largest absolute per-cell difference. Speed-up: reference packing "
         "time over the method's.\n";
  for (const CompareRow& r : t.rows)
    if (!r.entry.note.empty()) out << "\n- " << r.entry.method << ": " << r.entry.note << '\n';
  if (!t.cell_names.empty()) {
    out << "\n## Porosity per cell\n\n";
    markdown(out, cell_table(t));
  }
}

void write_compare_text(std::ostream& out, const CompareTable& t) {
  text(out, summary_table(t));
  for (const CompareRow& r : t.rows)
    if (!r.entry.note.empty()) out << "note: " << r.entry.method << ": " << r.entry.note << '\n';
  if (!t.cell_names.empty()) {
    out << '\n';
    text(out, cell_table(t));
  }
}

}  // namespace packbed
