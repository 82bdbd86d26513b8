// Reading a TOML file with toml++, its syntax errors turned into ConfigError "file:line: what",
// and the helpers the design and calibration readers share: file:line of a node, a value written
// back as TOML text, a table's keys checked against the allowed ones.
#pragma once

#include <toml++/toml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "study/common/config_error.hpp"
#include "study/common/nearest_name.hpp"
#include "study/common/number_text.hpp"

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

inline std::string line_of(const std::string& path, const toml::node& node) {
  return path + ":" + std::to_string(node.source().begin.line);
}

// A TOML value written back as TOML text, for apply_key.
inline std::string toml_text(const toml::node& node) {
  if (const auto* s = node.as_string()) {
    std::string out = "\"";
    for (char c : s->get()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return toml_float_text(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + toml_text(*a->get(k));
    return out + "]";
  }
  throw std::invalid_argument("must be a number, string, boolean or array");
}

template <class F>
void for_keys(const toml::table& table, const std::string& where, const std::string& prefix,
              const std::vector<std::string>& allowed, F f) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::optional<std::string> best = nearest_name(k, allowed);
      throw ConfigError(line_of(where, node) + ": unknown key '" + prefix + k + "' (" +
                        (best ? "did you mean '" + prefix + *best + "'? " : std::string()) +
                        prefix + " takes " + list + ")");
    }
    f(k, node);
  }
}

inline std::string required_string(const toml::node& node, const std::string& where,
                                   const std::string& key) {
  if (auto v = node.value<std::string>()) return *v;
  throw ConfigError(line_of(where, node) + ": " + key + " must be a string");
}

}  // namespace repose::study
