// Orthogonal arrays: the catalogue, full factorials, user arrays from CSV, and the strength check.
//
// An array has `runs` rows and one column per factor slot; entries are levels numbered from 1.
// Catalogue arrays are constructed where a construction exists: Rao-Hamming arrays over GF(q)
// (q = 2, 3, 4, 5: the rows are all vectors u of GF(q)^k, the columns all nonzero coefficient
// vectors c with leading coefficient 1, the entry u.c), columns in the order of the classical
// Taguchi tables for q = 2 (column j has the coefficient bits of j); mixed-level arrays by
// replacing a column group {a, b, a+b} of a two-level array by one four-level column (DOMAIN.md
// section 4); L12 by Plackett and Burman's cyclic generator; L18 is stored as a table. Every array
// is checked for strength 2 (each pair of columns shows every level pair equally often) by the
// tests, and user arrays when they are read.
#pragma once

#include <string>
#include <vector>

namespace repose::study {

struct OrthogonalArray {
  std::string name;                    // "L8(4^1 2^4)"
  std::vector<int> levels;             // per column
  std::vector<std::vector<int>> rows;  // rows[run][column], 1-based levels

  std::size_t runs() const { return rows.size(); }
  std::size_t columns() const { return levels.size(); }
};

// The catalogue names, smallest first.
std::vector<std::string> catalogue_names();
// A catalogue array by name ("L8(4^1 2^4)"; case and spaces are ignored);
// throws std::invalid_argument listing the names.
OrthogonalArray catalogue_array(const std::string& name);
// The full factorial of the given level counts (the first factor varies slowest).
OrthogonalArray full_factorial(const std::vector<int>& levels);
// Reads a user array: a header row naming the columns, one row per run, levels numbered from 1.
// Throws std::invalid_argument (with file and line) on bad input or if the array has not
// strength 2.
OrthogonalArray read_array_csv(const std::string& path);

// Whether every pair of columns is balanced; if not, says which pair and why in `problem`.
bool has_strength_two(const OrthogonalArray& array, std::string* problem = nullptr);

// "L8(2^7)"-style name from the column levels, e.g. {4,2,2,2,2} -> "4^1 2^4".
std::string level_signature(const std::vector<int>& levels);

}  // namespace repose::study
