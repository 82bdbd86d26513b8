// Checkpoint bytes: "key value" lines, then the world's bytes (aor_checkpoint.hpp).
#include "study/aor/aor_checkpoint.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "engine/fnv1a.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// Version 2 added the build line.
constexpr std::string_view kMagic = "repose aor checkpoint ";
constexpr std::string_view kFirstLine = "repose aor checkpoint 3\n";

AorPhase phase_named(const std::string& name) {
  for (AorPhase p : {AorPhase::settle, AorPhase::lift, AorPhase::rest}) {
    if (name == to_string(p)) return p;
  }
  throw std::runtime_error("unknown phase '" + name + "'");
}

// The header's lines in order; each parser takes the text after "key ".
class HeaderReader {
 public:
  explicit HeaderReader(std::string_view bytes) : bytes_(bytes) {}
  std::string text(const char* key) {
    const std::size_t end = bytes_.find('\n', at_);
    if (end == std::string_view::npos)
      throw std::runtime_error("truncated before " + std::string(key));
    const std::string_view line = bytes_.substr(at_, end - at_);
    const std::string prefix = std::string(key) + " ";
    if (line.substr(0, prefix.size()) != prefix) {
      throw std::runtime_error("expected '" + std::string(key) + "', found '" +
                               std::string(line.substr(0, 40)) + "'");
    }
    at_ = end + 1;
    return std::string(line.substr(prefix.size()));
  }
  double real(const char* key) {
    const std::string t = text(key);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || errno != 0) {
      throw std::runtime_error(std::string(key) + ": not a number: '" + t + "'");
    }
    return v;
  }
  unsigned long long whole(const char* key) {
    const std::string t = text(key);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
    if (t.empty() || t[0] == '-' || *end != '\0' || errno != 0) {
      throw std::runtime_error(std::string(key) + ": not a whole number: '" + t + "'");
    }
    return v;
  }
  bool flag(const char* key) {
    const unsigned long long v = whole(key);
    if (v > 1) throw std::runtime_error(std::string(key) + ": not 0 or 1");
    return v == 1;
  }
  std::string_view rest() const { return bytes_.substr(at_); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string configuration_fingerprint(const TestConfig& config) {
  engine::Fnv1a h;
  h.mix(to_toml(config, ""));
  return h.hex();
}

std::string checkpoint_bytes(const AorCheckpoint& c) {
  std::string out(kFirstLine);
  auto line = [&out](const char* key, const std::string& value) {
    out += key;
    out += ' ';
    out += value;
    out += '\n';
  };
  line("build", c.build);
  line("configuration", c.configuration);
  line("seed", std::to_string(c.seed));
  line("step", std::to_string(c.step));
  line("time_s", exact_hex_text(c.time_s));
  line("phase", to_string(c.phase));
  line("phase_start_s", exact_hex_text(c.phase_start_s));
  line("steps_into_check", std::to_string(c.steps_into_check));
  line("energy_test", c.guard.energy_test ? "1" : "0");
  line("budget_j", exact_hex_text(c.guard.budget_j));
  line("settled", c.settled ? "1" : "0");
  line("lifted", c.lifted ? "1" : "0");
  line("settle_time_s", exact_hex_text(c.settle_time_s));
  line("lift_time_s", exact_hex_text(c.lift_time_s));
  line("wall_mass_end_of_lift_kg", exact_hex_text(c.wall_mass_end_of_lift_kg));
  line("sampled_count", std::to_string(c.sampled.count));
  line("sampled_number_mean_m", exact_hex_text(c.sampled.number_mean_m));
  line("sampled_d10_m", exact_hex_text(c.sampled.d10_m));
  line("sampled_d50_m", exact_hex_text(c.sampled.d50_m));
  line("sampled_d90_m", exact_hex_text(c.sampled.d90_m));
  line("particles_generated", std::to_string(c.particles_generated));
  line("porosity_settled", exact_hex_text(c.porosity_settled));
  line("wall_time_s", exact_hex_text(c.wall_time_s));
  line("world_state_bytes", std::to_string(c.world_state.size()));
  out += c.world_state;
  return out;
}

AorCheckpoint parse_checkpoint(std::string_view bytes) {
  if (bytes.substr(0, kFirstLine.size()) != kFirstLine) {
    if (bytes.substr(0, kMagic.size()) != kMagic)
      throw std::runtime_error("not a Repose AOR checkpoint");
    const std::string_view rest = bytes.substr(kMagic.size());
    throw std::runtime_error(
        "a checkpoint of format version " +
        std::string(rest.substr(0, std::min<std::size_t>(rest.find('\n'), 8))) +
        "; this build reads version " + std::string(kFirstLine.substr(kMagic.size(), 1)));
  }
  HeaderReader r(bytes.substr(kFirstLine.size()));
  AorCheckpoint c;
  c.build = r.text("build");
  c.configuration = r.text("configuration");
  c.seed = static_cast<unsigned long>(r.whole("seed"));
  c.step = static_cast<std::int64_t>(r.whole("step"));
  c.time_s = r.real("time_s");
  c.phase = phase_named(r.text("phase"));
  c.phase_start_s = r.real("phase_start_s");
  c.steps_into_check = static_cast<std::int64_t>(r.whole("steps_into_check"));
  c.guard.energy_test = r.flag("energy_test");
  c.guard.budget_j = r.real("budget_j");
  c.settled = r.flag("settled");
  c.lifted = r.flag("lifted");
  c.settle_time_s = r.real("settle_time_s");
  c.lift_time_s = r.real("lift_time_s");
  c.wall_mass_end_of_lift_kg = r.real("wall_mass_end_of_lift_kg");
  c.sampled.count = static_cast<std::size_t>(r.whole("sampled_count"));
  c.sampled.number_mean_m = r.real("sampled_number_mean_m");
  c.sampled.d10_m = r.real("sampled_d10_m");
  c.sampled.d50_m = r.real("sampled_d50_m");
  c.sampled.d90_m = r.real("sampled_d90_m");
  c.particles_generated = static_cast<std::size_t>(r.whole("particles_generated"));
  c.porosity_settled = r.real("porosity_settled");
  c.wall_time_s = r.real("wall_time_s");
  const unsigned long long size = r.whole("world_state_bytes");
  if (r.rest().size() != size) {
    throw std::runtime_error("the world state is " + std::to_string(r.rest().size()) +
                             " bytes, the header says " + std::to_string(size) + ": truncated");
  }
  c.world_state = std::string(r.rest());
  return c;
}

}  // namespace repose::study
