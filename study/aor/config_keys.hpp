// The keys of a test configuration: one entry per key with its unit, its meaning, how it is read
// from TOML and written back, and when it is written. Internal to the test configuration:
// test_config.cpp reads and writes configurations through this table, config_validation.cpp
// checks the values it has read.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "study/aor/test_config.hpp"
#include "study/common/toml_file.hpp"

namespace repose::study::config_keys {

// A key's setter receives the TOML node and throws std::invalid_argument with a message if the
// value is of the wrong type or out of the key's own range.
using Setter = std::function<void(TestConfig&, const toml::node&)>;
using Getter = std::function<std::string(const TestConfig&)>;

struct KeySpec {
  std::string key;   // "section.name"
  std::string unit;  // "m", "Pa", "-", ...
  std::string doc;
  Setter set;
  Getter get;
  // Whether to_toml writes the key: keys of an alternative input form (the direct stiffnesses)
  // are written only when that form is in use, so that a configuration's text, and the
  // fingerprints hashed from it, are those of the form it uses. Empty: always.
  std::function<bool(const TestConfig&)> written = {};
};

// Every key, in the order configurations are written (to_toml).
const std::vector<KeySpec>& key_table();
// The entry of "section.name", or nullptr.
const KeySpec* find_key(const std::string& key);

}  // namespace repose::study::config_keys
