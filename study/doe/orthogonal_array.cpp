#include "study/doe/orthogonal_array.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace repose::study {

namespace {

// Arithmetic of GF(q) for q = 2, 3, 5 (integers mod q) and q = 4 (polynomials over GF(2) modulo
// x^2 + x + 1, elements 0, 1, x = 2, x + 1 = 3).
struct GaloisField {
  int q;
  int add(int a, int b) const { return q == 4 ? (a ^ b) : (a + b) % q; }
  int mul(int a, int b) const {
    if (q != 4) return (a * b) % q;
    static const int table[4][4] = {{0, 0, 0, 0}, {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}};
    return table[a][b];
  }
};

int power(int base, int exponent) {
  int p = 1;
  for (int i = 0; i < exponent; ++i) p *= base;
  return p;
}

// Digits of n in base q, most significant first, k of them.
std::vector<int> digits(int n, int q, int k) {
  std::vector<int> d(k);
  for (int i = k - 1; i >= 0; --i) {
    d[i] = n % q;
    n /= q;
  }
  return d;
}

// Rao-Hamming array of strength 2 with q^k runs and (q^k - 1)/(q - 1) columns of q levels.
OrthogonalArray rao_hamming(int q, int k) {
  const GaloisField f{q};
  std::vector<std::vector<int>> coefficients;
  if (q == 2) {
    // Taguchi's order: column j takes bit i of j as the coefficient of the i-th row digit
    // (the first digit is the most significant).
    for (int j = 1; j < power(2, k); ++j) {
      std::vector<int> c(k);
      for (int i = 0; i < k; ++i) c[i] = (j >> i) & 1;
      coefficients.push_back(c);
    }
  } else {
    // Nonzero vectors whose first nonzero coefficient is 1, in increasing order of the vector
    // read with the first coefficient least significant.
    for (int n = 1; n < power(q, k); ++n) {
      std::vector<int> c = digits(n, q, k);
      std::reverse(c.begin(), c.end());
      const auto lead = std::find_if(c.begin(), c.end(), [](int v) { return v != 0; });
      if (*lead == 1) coefficients.push_back(c);
    }
  }
  OrthogonalArray a;
  a.levels.assign(coefficients.size(), q);
  for (int r = 0; r < power(q, k); ++r) {
    const std::vector<int> u = digits(r, q, k);
    std::vector<int> row;
    for (const std::vector<int>& c : coefficients) {
      int v = 0;
      for (int i = 0; i < k; ++i) v = f.add(v, f.mul(u[i], c[i]));
      row.push_back(v + 1);
    }
    a.rows.push_back(row);
  }
  a.name = "L" + std::to_string(a.runs()) + "(" + level_signature(a.levels) + ")";
  return a;
}

// Replaces columns a, b (0-based) of a two-level array, whose interaction column is ab, by one
// four-level column placed first: (1,1) -> 1, (1,2) -> 2, (2,1) -> 3, (2,2) -> 4.
OrthogonalArray merge_four_level(const OrthogonalArray& two, int a, int b, int ab) {
  OrthogonalArray out;
  out.levels.push_back(4);
  for (std::size_t c = 0; c < two.columns(); ++c) {
    if (static_cast<int>(c) != a && static_cast<int>(c) != b && static_cast<int>(c) != ab) {
      out.levels.push_back(2);
    }
  }
  for (const auto& row : two.rows) {
    std::vector<int> r{2 * (row[a] - 1) + row[b]};
    for (std::size_t c = 0; c < two.columns(); ++c) {
      if (static_cast<int>(c) != a && static_cast<int>(c) != b && static_cast<int>(c) != ab) {
        r.push_back(row[c]);
      }
    }
    out.rows.push_back(r);
  }
  out.name = "L" + std::to_string(out.runs()) + "(" + level_signature(out.levels) + ")";
  return out;
}

// Plackett-Burman L12(2^11): cyclic shifts of + + - + + + - - - + -, then a row of minuses.
OrthogonalArray plackett_burman_12() {
  const int generator[11] = {1, 1, 0, 1, 1, 1, 0, 0, 0, 1, 0};
  OrthogonalArray a;
  a.levels.assign(11, 2);
  for (int r = 0; r < 11; ++r) {
    std::vector<int> row(11);
    for (int c = 0; c < 11; ++c) row[c] = generator[(c + r) % 11] ? 2 : 1;
    a.rows.push_back(row);
  }
  a.rows.insert(a.rows.begin(), std::vector<int>(11, 1));
  a.name = "L12(2^11)";
  return a;
}

// L18(2^1 3^7), Taguchi's table.
OrthogonalArray l18() {
  OrthogonalArray a;
  a.name = "L18(2^1 3^7)";
  a.levels = {2, 3, 3, 3, 3, 3, 3, 3};
  a.rows = {{1, 1, 1, 1, 1, 1, 1, 1}, {1, 1, 2, 2, 2, 2, 2, 2}, {1, 1, 3, 3, 3, 3, 3, 3},
            {1, 2, 1, 1, 2, 2, 3, 3}, {1, 2, 2, 2, 3, 3, 1, 1}, {1, 2, 3, 3, 1, 1, 2, 2},
            {1, 3, 1, 2, 1, 3, 2, 3}, {1, 3, 2, 3, 2, 1, 3, 1}, {1, 3, 3, 1, 3, 2, 1, 2},
            {2, 1, 1, 3, 3, 2, 2, 1}, {2, 1, 2, 1, 1, 3, 3, 2}, {2, 1, 3, 2, 2, 1, 1, 3},
            {2, 2, 1, 2, 3, 1, 3, 2}, {2, 2, 2, 3, 1, 2, 1, 3}, {2, 2, 3, 1, 2, 3, 2, 1},
            {2, 3, 1, 3, 2, 3, 1, 2}, {2, 3, 2, 1, 3, 1, 2, 3}, {2, 3, 3, 2, 1, 2, 3, 1}};
  return a;
}

std::string normalise(std::string name) {
  std::string out;
  for (char c : name) {
    if (c == ' ') continue;
    out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

const std::vector<OrthogonalArray>& catalogue() {
  static const std::vector<OrthogonalArray> arrays = [] {
    const OrthogonalArray l16 = rao_hamming(2, 4);
    std::vector<OrthogonalArray> a = {
        rao_hamming(2, 2),                             // L4(2^3)
        rao_hamming(2, 3),                             // L8(2^7)
        merge_four_level(rao_hamming(2, 3), 0, 1, 2),  // L8(4^1 2^4)
        rao_hamming(3, 2),                             // L9(3^4)
        plackett_burman_12(),                          // L12(2^11)
        l16,                                           // L16(2^15)
        rao_hamming(4, 2),                             // L16(4^5)
        merge_four_level(l16, 0, 1, 2),                // L16(4^1 2^12)
        l18(),                                         // L18(2^1 3^7)
        rao_hamming(5, 2),                             // L25(5^6)
        rao_hamming(3, 3),                             // L27(3^13)
        rao_hamming(2, 5),                             // L32(2^31)
    };
    return a;
  }();
  return arrays;
}

}  // namespace

std::string level_signature(const std::vector<int>& levels) {
  std::string out;
  for (std::size_t i = 0; i < levels.size();) {
    std::size_t j = i;
    while (j < levels.size() && levels[j] == levels[i]) ++j;
    if (!out.empty()) out += ' ';
    out += std::to_string(levels[i]);
    out += '^';
    out += std::to_string(j - i);
    i = j;
  }
  return out;
}

std::vector<std::string> catalogue_names() {
  std::vector<std::string> names;
  for (const OrthogonalArray& a : catalogue()) names.push_back(a.name);
  return names;
}

OrthogonalArray catalogue_array(const std::string& name) {
  const std::string wanted = normalise(name);
  for (const OrthogonalArray& a : catalogue()) {
    if (normalise(a.name) == wanted) return a;
  }
  std::string list;
  for (const std::string& n : catalogue_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown array \"" + name + "\"; the catalogue has " + list +
                              ", or use \"auto\", \"full_factorial\" or a CSV file");
}

OrthogonalArray full_factorial(const std::vector<int>& levels) {
  OrthogonalArray a;
  a.levels = levels;
  std::size_t total = 1;
  for (int l : levels) total *= static_cast<std::size_t>(l);
  for (std::size_t r = 0; r < total; ++r) {
    std::vector<int> row(levels.size());
    std::size_t rest = r;
    for (std::size_t c = levels.size(); c-- > 0;) {
      row[c] = static_cast<int>(rest % static_cast<std::size_t>(levels[c])) + 1;
      rest /= static_cast<std::size_t>(levels[c]);
    }
    a.rows.push_back(row);
  }
  a.name = "full factorial (" + level_signature(levels) + ")";
  return a;
}

bool has_strength_two(const OrthogonalArray& a, std::string* problem) {
  auto fail = [problem](const std::string& why) {
    if (problem) *problem = why;
    return false;
  };
  if (a.rows.empty()) return fail("the array has no runs");
  for (std::size_t r = 0; r < a.runs(); ++r) {
    if (a.rows[r].size() != a.columns()) {
      return fail("run " + std::to_string(r + 1) + " has " + std::to_string(a.rows[r].size()) +
                  " entries, not " + std::to_string(a.columns()));
    }
    for (std::size_t c = 0; c < a.columns(); ++c) {
      if (a.rows[r][c] < 1 || a.rows[r][c] > a.levels[c]) {
        return fail("run " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) +
                    ": level " + std::to_string(a.rows[r][c]) + " is outside 1.." +
                    std::to_string(a.levels[c]));
      }
    }
  }
  for (std::size_t i = 0; i < a.columns(); ++i) {
    for (std::size_t j = i + 1; j < a.columns(); ++j) {
      const std::size_t cells =
          static_cast<std::size_t>(a.levels[i]) * static_cast<std::size_t>(a.levels[j]);
      if (a.runs() % cells != 0) {
        return fail("columns " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                    " cannot be balanced: " + std::to_string(a.runs()) + " runs for " +
                    std::to_string(cells) + " level pairs");
      }
      std::map<std::pair<int, int>, std::size_t> count;
      for (const auto& row : a.rows) ++count[{row[i], row[j]}];
      for (int u = 1; u <= a.levels[i]; ++u) {
        for (int v = 1; v <= a.levels[j]; ++v) {
          if (count[{u, v}] != a.runs() / cells) {
            return fail("columns " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                        " are not balanced: levels (" + std::to_string(u) + ", " +
                        std::to_string(v) + ") occur " + std::to_string(count[{u, v}]) +
                        " times, not " + std::to_string(a.runs() / cells));
          }
        }
      }
    }
  }
  return true;
}

OrthogonalArray read_array_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the array file");
  OrthogonalArray a;
  std::string line;
  std::size_t line_number = 0, header_columns = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (header_columns == 0) {
      header_columns = cells.size();
      continue;
    }
    if (cells.size() != header_columns) {
      throw std::invalid_argument(path + ":" + std::to_string(line_number) + ": " +
                                  std::to_string(cells.size()) + " entries, the header has " +
                                  std::to_string(header_columns));
    }
    std::vector<int> row;
    for (const std::string& c : cells) {
      std::size_t used = 0;
      int v = 0;
      try {
        v = std::stoi(c, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || c.find_first_not_of(" \t", used) != std::string::npos || v < 1) {
        throw std::invalid_argument(path + ":" + std::to_string(line_number) + ": \"" + c +
                                    "\" is not a level (levels are numbered from 1)");
      }
      row.push_back(v);
    }
    a.rows.push_back(row);
  }
  if (a.rows.empty()) throw std::invalid_argument(path + ": the array has no runs");
  a.levels.assign(header_columns, 1);
  for (const auto& row : a.rows) {
    for (std::size_t c = 0; c < header_columns; ++c) a.levels[c] = std::max(a.levels[c], row[c]);
  }
  // A column cannot have more levels than there are runs (found by fuzzing: a level of 277777777
  // overflowed the level-pair count).
  for (std::size_t c = 0; c < header_columns; ++c) {
    if (static_cast<std::size_t>(a.levels[c]) > a.rows.size()) {
      throw std::invalid_argument(path + ": column " + std::to_string(c + 1) + " has level " +
                                  std::to_string(a.levels[c]) + ", more than the " +
                                  std::to_string(a.rows.size()) + " runs");
    }
  }
  a.name = path;
  std::string problem;
  if (!has_strength_two(a, &problem)) {
    throw std::invalid_argument(path + ": not an orthogonal array of strength 2: " + problem);
  }
  return a;
}

}  // namespace repose::study
