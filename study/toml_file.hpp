// Reading a TOML file with toml++, its syntax errors turned into ConfigError "file:line: what".
#pragma once

#include <toml++/toml.h>

#include <string>

#include "study/test_config.hpp"

namespace repose::study {

inline toml::table parse_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    throw ConfigError(path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                      std::string(e.description()));
  }
}

}  // namespace repose::study
