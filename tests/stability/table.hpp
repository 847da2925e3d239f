#pragma once
// The stability table: one row per case, one column per mode, each cell the measured figure
// against its threshold.
#include <ostream>
#include <vector>

#include "suite.hpp"

namespace ssao::stability {

struct Cell {
  std::string mode;
  double value, threshold;
  bool pass;
};

struct Row {
  const Case* source;
  std::vector<Cell> cells;
};

// Measures every limit of `c` (NaN is a failure: the figure could not be measured).
Row measure(Context& context, const Case& c);

// Plain text for a terminal, or Markdown for docs/ROBUSTNESS.md: the cases' notes as a list, then
// the table.
void printTable(std::ostream& out, const std::vector<Row>& rows, bool markdown);

}  // namespace ssao::stability
