#pragma once
// The paper-vs-library comparison table printed by the examples and the showcase.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace table {

/// One row: quantity, the paper's value, lumbricus' value, unit, and a note.
struct Row {
  std::string quantity;
  double paper;
  double lumbricus;
  std::string unit;
  std::string note;
};

/// Relative difference (lumbricus - paper) / |paper| (0 when both are 0).
inline double relative(double paper, double ours) {
  if (paper == 0) return ours == 0 ? 0.0 : INFINITY;
  return (ours - paper) / std::abs(paper);
}

/// Prints the rows as an aligned table.
inline void print(const std::vector<Row>& rows, std::FILE* out = stdout) {
  std::fprintf(out, "%-52s %12s %12s %9s  %s\n", "quantity", "paper", "lumbricus", "rel.diff",
               "unit / note");
  std::fprintf(out, "%s\n", std::string(110, '-').c_str());
  for (const Row& r : rows)
    std::fprintf(out, "%-52s %12.6g %12.6g %+8.2f%%  %s%s%s\n", r.quantity.c_str(), r.paper,
                 r.lumbricus, 100.0 * relative(r.paper, r.lumbricus), r.unit.c_str(),
                 r.note.empty() ? "" : "; ", r.note.c_str());
}

}  // namespace table
