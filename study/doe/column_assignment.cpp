#include "study/doe/column_assignment.hpp"

#include <optional>

#include "study/common/number_text.hpp"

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

std::optional<AutoArray> choose_auto_array(const std::vector<ColumnRequest>& factors) {
  std::optional<AutoArray> smallest;
  for (const std::string& name : catalogue_names()) {
    OrthogonalArray array = catalogue_array(name);
    ColumnAssignment assignment = assign_columns(array, factors);
    if (assignment.fits()) {
      smallest = AutoArray{std::move(array), std::move(assignment), ""};
      break;
    }
  }
  std::vector<int> levels;
  double combinations = 1;  // in double: many factors overflow an integer
  for (const ColumnRequest& f : factors) {
    levels.push_back(f.levels);
    combinations *= f.levels;
  }
  // One factor's "full factorial" is its levels once each, with no degree of freedom left for
  // the error: the catalogue array repeats them instead.
  const bool small =
      factors.size() >= 2 && (smallest ? combinations <= static_cast<double>(smallest->array.runs())
                                       : combinations <= 4096);
  OrthogonalArray full = small ? full_factorial(levels) : OrthogonalArray{};
  ColumnAssignment full_assignment;
  if (small) full_assignment = assign_columns(full, factors);
  if (small && full_assignment.fits()) {
    std::string choice = "auto: the full factorial (" + std::to_string(full.runs()) + " runs)";
    choice += smallest
                  ? " is no larger than the smallest catalogue array that holds the factors, " +
                        smallest->array.name + " (" + std::to_string(smallest->array.runs()) +
                        " runs)"
                  : std::string(" (no catalogue array holds the factors)");
    return AutoArray{std::move(full), std::move(full_assignment), choice};
  }
  if (smallest) {
    smallest->choice = "auto: " + smallest->array.name +
                       ", the smallest catalogue array that holds the factors (their full "
                       "factorial has " +
                       significant_digits_text(combinations, 12) + " runs)";
  }
  return smallest;
}

}  // namespace repose::study
