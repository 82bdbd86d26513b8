// Which column of an orthogonal array carries which factor. A design may name a factor's column
// (the paper's L8(4^1 2^4) puts the four-level particle size in column 1); the others take the
// first free column with their number of levels, in the order the factors are given. The columns
// no factor takes stay empty, and their variation estimates the error (analysis/analysis.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/doe/orthogonal_array.hpp"

namespace repose::study {

struct ColumnRequest {
  std::string factor;                 // the factor's name, for the messages ("A")
  int levels = 2;                     // its number of levels
  std::optional<std::size_t> column;  // 0-based, where the design names the column
};

struct ColumnAssignment {
  std::vector<std::size_t> columns;  // 0-based, one per factor; empty when they do not fit
  std::string problem;               // why they do not fit, in a sentence; empty when they do
  bool fits() const { return problem.empty(); }
};

// Requested columns first, then every other factor to the first free column of its level count.
// When the factors do not fit, `problem` names the first factor whose requested column is beyond
// the array, has another level count or was requested before, else the level counts that the
// array's columns cannot hold.
ColumnAssignment assign_columns(const OrthogonalArray& array,
                                const std::vector<ColumnRequest>& factors);

// What array = "auto" picks: the full factorial of two or more factors when it has no more runs
// than the smallest catalogue array that holds them (it estimates every interaction too),
// else that array; `choice` says which and why in a sentence.
struct AutoArray {
  OrthogonalArray array;
  ColumnAssignment assignment;
  std::string choice;
};
// None when neither the catalogue nor the full factorial holds the factors.
std::optional<AutoArray> choose_auto_array(const std::vector<ColumnRequest>& factors);

}  // namespace repose::study
