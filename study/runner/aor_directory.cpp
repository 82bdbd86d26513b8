// The output directory of one AOR test (see aor_directory.hpp).
#include "study/runner/aor_directory.hpp"

#include <map>
#include <sstream>

#include "study/common/config_error.hpp"

namespace repose::study {

namespace fs = std::filesystem;

namespace {

// The files that mark a study's (repose run), a merged study's or a calibration's directory.
constexpr const char* kStudyFiles[] = {"fingerprint.txt", "design.toml", "runs.csv",
                                       "calibration.md", "evaluations.csv"};

// Each key's value text in a configuration (to_toml without its comments), by key.
std::map<std::string, std::string> key_values(const TestConfig& config) {
  std::map<std::string, std::string> out;
  std::istringstream lines(to_toml(config, ""));
  std::string line, section;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    const auto comment = line.find(" # ", eq);
    std::string value =
        line.substr(eq + 3, comment == std::string::npos ? comment : comment - eq - 3);
    while (!value.empty() && value.back() == ' ') value.pop_back();
    out[section + "." + line.substr(0, eq)] = value;
  }
  return out;
}

// The keys whose values differ, "material.friction = 0.4 now, 0.5 there", at most 4.
std::string differing_keys(const TestConfig& now, const TestConfig& there) {
  const auto a = key_values(now), b = key_values(there);
  std::map<std::string, std::string> keys = a;
  keys.insert(b.begin(), b.end());
  const auto value_in = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string("(not given)") : it->second;
  };
  std::string text;
  std::size_t count = 0;
  for (const auto& entry : keys) {
    const std::string& key = entry.first;
    if (value_in(a, key) == value_in(b, key)) continue;
    if (++count <= 4) {
      text += (count > 1 ? "; " : "") + key + " = " + value_in(a, key) + " now, " +
              value_in(b, key) + " there";
    }
  }
  if (count > 4) text += "; and " + std::to_string(count - 4) + " more";
  return text;
}

}  // namespace

std::optional<AorDirectoryConflict> aor_directory_conflict(const fs::path& dir,
                                                           const TestConfig& config) {
  for (const char* file : kStudyFiles) {
    if (fs::exists(dir / file)) {
      return AorDirectoryConflict{true, dir.string() +
                                            " is a study's or calibration's results "
                                            "directory (it holds " +
                                            std::string(file) +
                                            "); a single test never writes there: use another "
                                            "--out"};
    }
  }
  const fs::path recorded = dir / "config.toml";
  if (!fs::exists(recorded)) {
    if (!fs::exists(dir / "result.csv")) return std::nullopt;
    return AorDirectoryConflict{false, dir.string() +
                                           " holds a result.csv without the config.toml that "
                                           "says which configuration it belongs to"};
  }
  std::string difference;
  try {
    const TestConfig there = load_test_config(recorded.string());
    if (to_toml(there, "") == to_toml(config, "")) return std::nullopt;
    difference = differing_keys(config, there);
  } catch (const ConfigError& e) {
    difference = "its config.toml does not load: " + std::string(e.what());
  }
  return AorDirectoryConflict{
      false, dir.string() + " holds the results of another configuration (" + difference + ")"};
}

}  // namespace repose::study
