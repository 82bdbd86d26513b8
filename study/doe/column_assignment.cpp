#include "study/doe/column_assignment.hpp"

namespace repose::study {

namespace {

// The assignment, or no columns when the factors do not fit.
std::vector<std::size_t> first_fit(const OrthogonalArray& a,
                                   const std::vector<ColumnRequest>& factors) {
  std::vector<bool> used(a.columns(), false);
  std::vector<std::size_t> assigned(factors.size());
  for (std::size_t f = 0; f < factors.size(); ++f) {
    if (!factors[f].column) continue;
    const std::size_t c = *factors[f].column;
    if (c >= a.columns() || used[c] || a.levels[c] != factors[f].levels) return {};
    used[c] = true;
    assigned[f] = c;
  }
  for (std::size_t f = 0; f < factors.size(); ++f) {
    if (factors[f].column) continue;
    std::size_t c = 0;
    while (c < a.columns() && (used[c] || a.levels[c] != factors[f].levels)) ++c;
    if (c == a.columns()) return {};
    used[c] = true;
    assigned[f] = c;
  }
  return assigned;
}

// What is wrong with factor f's requested column, or "" when nothing is.
std::string requested_column_problem(const OrthogonalArray& a,
                                     const std::vector<ColumnRequest>& factors, std::size_t f) {
  const ColumnRequest& factor = factors[f];
  const std::size_t c = *factor.column;
  if (c >= a.columns()) {
    return "factor " + factor.factor + " asks for column " + std::to_string(c + 1) +
           " of an array with " + std::to_string(a.columns());
  }
  if (a.levels[c] != factor.levels) {
    return "factor " + factor.factor + " has " + std::to_string(factor.levels) +
           " levels but column " + std::to_string(c + 1) + " has " + std::to_string(a.levels[c]);
  }
  for (std::size_t g = 0; g < f; ++g) {
    if (factors[g].column == factor.column) {
      return "factors " + factors[g].factor + " and " + factor.factor + " both ask for column " +
             std::to_string(c + 1);
    }
  }
  return "";
}

}  // namespace

ColumnAssignment assign_columns(const OrthogonalArray& array,
                                const std::vector<ColumnRequest>& factors) {
  ColumnAssignment out;
  out.columns = first_fit(array, factors);
  if (!out.columns.empty() || factors.empty()) return out;
  for (std::size_t f = 0; f < factors.size() && out.problem.empty(); ++f) {
    if (factors[f].column) out.problem = requested_column_problem(array, factors, f);
  }
  if (out.problem.empty()) {
    std::vector<int> levels;
    for (const ColumnRequest& factor : factors) levels.push_back(factor.levels);
    out.problem = "its columns (" + level_signature(array.levels) +
                  ") cannot hold factors with levels " + level_signature(levels);
  }
  return out;
}

}  // namespace repose::study
