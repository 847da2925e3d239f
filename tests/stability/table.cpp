#include "table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ssao::stability {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string cellText(const Cell& c, Bound bound, bool markdown) {
  const char* sign = bound == Bound::AtLeast ? (c.pass ? "≥" : "<") : (c.pass ? "≤" : ">");
  const std::string value =
      bound == Bound::MagnitudeAtMost ? "|" + number(c.value) + "|" : number(c.value);
  const std::string text = value + " " + sign + " " + number(c.threshold);
  if (c.pass) return text;
  return markdown ? "**FAIL " + text + "**" : "FAIL " + text;
}

// Columns in the order of modes(), those some row measures.
std::vector<std::string> columns(const std::vector<Row>& rows) {
  std::vector<std::string> names;
  for (const Mode& m : modes())
    for (const Row& r : rows)
      if (std::any_of(r.cells.begin(), r.cells.end(),
                      [&](const Cell& c) { return c.mode == m.name; })) {
        names.push_back(m.name);
        break;
      }
  return names;
}

std::vector<std::vector<std::string>> grid(const std::vector<Row>& rows, bool markdown) {
  const std::vector<std::string> cols = columns(rows);
  std::vector<std::vector<std::string>> g;
  std::vector<std::string> header = {"case", "figure"};
  header.insert(header.end(), cols.begin(), cols.end());
  g.push_back(header);
  for (const Row& r : rows) {
    std::vector<std::string> line = {r.source->name, r.source->figure};
    for (const std::string& col : cols) {
      auto it = std::find_if(r.cells.begin(), r.cells.end(),
                             [&](const Cell& c) { return c.mode == col; });
      line.push_back(it == r.cells.end() ? "–" : cellText(*it, r.source->bound, markdown));
    }
    g.push_back(line);
  }
  return g;
}

// Display width of UTF-8 text: its code points.
size_t displayWidth(const std::string& s) {
  return static_cast<size_t>(std::count_if(
      s.begin(), s.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

}  // namespace

Row measure(Context& context, const Case& c) {
  Row row{&c, {}};
  for (const Limit& l : c.limits) {
    const double v = c.measure(context, modeNamed(l.mode));
    bool pass = v <= l.threshold;  // NaN fails every bound
    if (c.bound == Bound::AtLeast) pass = v >= l.threshold;
    if (c.bound == Bound::MagnitudeAtMost) pass = std::abs(v) <= l.threshold;
    row.cells.push_back({l.mode, v, l.threshold, pass});
  }
  return row;
}

void printTable(std::ostream& out, const std::vector<Row>& rows, bool markdown) {
  const auto g = grid(rows, markdown);
  if (markdown) {
    // A "|" inside a cell (|ΔAO|, |figure|) would end it.
    auto escaped = [](const std::string& s) {
      std::string e;
      for (char ch : s) e += ch == '|' ? std::string("\\|") : std::string(1, ch);
      return e;
    };
    for (const Row& r : rows)
      if (!r.source->note.empty()) out << "- " << r.source->name << ": " << r.source->note << ".\n";
    out << "\n";
    for (size_t r = 0; r < g.size(); ++r) {
      out << "|";
      for (const std::string& cell : g[r]) out << " " << escaped(cell) << " |";
      out << "\n";
      if (r == 0) {
        out << "|";
        for (size_t i = 0; i < g[r].size(); ++i) out << " --- |";
        out << "\n";
      }
    }
    return;
  }
  std::vector<size_t> width(g[0].size(), 0);
  for (const auto& line : g)
    for (size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], displayWidth(line[i]));
  for (const auto& line : g) {
    for (size_t i = 0; i < line.size(); ++i)
      out << line[i] << std::string(width[i] - displayWidth(line[i]) + 2, ' ');
    out << "\n";
  }
}

}  // namespace ssao::stability
