// Numbers as text: the few printf formats the study layer writes, in one place, named for what
// they keep of the double. Files read back by Repose (checkpoints, calibrated.toml, design and
// configuration text) need every bit or the shortest text that reads back the same; reports and
// messages round to a few significant digits. Each function is exactly one printf conversion, so
// the bytes of runs.csv, the reports and the messages do not depend on which caller formats.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace repose::study {

// printf "%.*g": `digits` significant digits, trailing zeros dropped ("34.57", "1e-05").
inline std::string significant_digits_text(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

// printf "%.*f": `decimals` digits after the point ("0.450").
inline std::string decimals_text(double value, int decimals) {
  char text[352];  // %f of the largest double has 309 digits before the point
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// printf "%a": hexadecimal, every bit of the double; strtod reads it back exactly.
inline std::string exact_hex_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

// The fewest significant digits (6 to 17) whose "%.*g" text reads back to the same double:
// "0.45" rather than "0.45000000000000001".
inline std::string round_trip_text(double value) {
  std::string text;
  for (int digits = 6; digits <= 17; ++digits) {
    text = significant_digits_text(value, digits);
    if (std::strtod(text.c_str(), nullptr) == value) break;
  }
  return text;
}

// A number's text as a TOML float: "3" becomes "3.0" (TOML would read "3" as an integer);
// "0.45", "1e-05", "inf" and "nan" are floats already.
inline std::string as_toml_float(std::string text) {
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

// A double as the shortest TOML float text that reads back to the same value ("0.45", "1e-05").
inline std::string toml_float_text(double value) {
  return as_toml_float(round_trip_text(value));
}

}  // namespace repose::study
