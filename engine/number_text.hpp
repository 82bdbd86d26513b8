// Numbers in the engine's error messages (engine-internal): as an ostream writes them with the
// given number of significant digits (default notation: 1e+07, 0.0025).
#pragma once

#include <sstream>
#include <string>

namespace repose::engine::detail {

inline std::string number_text(double value, int significant_digits) {
  std::ostringstream out;
  out.precision(significant_digits);
  out << value;
  return out.str();
}

}  // namespace repose::engine::detail
