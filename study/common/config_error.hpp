// The error of every input reader (test configurations, designs, arrays, responses, calibrations):
// its message starts with "file:line: key" wherever the input has them, and the command line
// prints it as it is, with exit code 2.
#pragma once

#include <stdexcept>

namespace repose::study {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace repose::study
