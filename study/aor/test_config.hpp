// The test configuration: one TOML file with material, size distribution, test geometry, solver
// and measurement settings (see designs/pa3200_base.toml). SI units throughout.
//
// Every key is listed once in the key table of config_keys.cpp with its unit, default and meaning;
// `repose aor --defaults` prints that table as a commented TOML file. Unknown keys, wrong types and
// values out of range are errors that name the file, the line and the key.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/definitions.hpp"
#include "study/aor/psd.hpp"
#include "study/common/config_error.hpp"

namespace repose::study {

struct MaterialConfig {
  double density_kg_m3 = 1000.0;    // Table 5
  engine::ContactModelDef contact;  // modulus, ratio, friction, rolling, damping, Hamaker
  engine::MassModel mass_model = engine::MassModel::disk;
  double thickness_m = 1.0;  // disk mass model (PFC2D's unit thickness)
  engine::MotionDampingDef damping;
};

// How the cylinder is filled: "dense", drop and roll to 1.1 times the fill height, settled and
// trimmed to it; "porosity", the count of disks that gives test.porosity in the fill region, placed
// loosely over it (loose_deposition in packing.hpp), settled, not trimmed.
enum class FillMethod { dense, porosity };

struct TestGeometry {
  double cylinder_diameter_m = 2.0e-3;  // D
  double cylinder_height_m = 6.0e-3;    // H
  double plate_width_m = 4.0e-3;        // L
  double lift_speed_m_s = 6.0e-3;       // V
  double fill_height_m = 0;             // 0: fill the cylinder to H
  FillMethod fill = FillMethod::dense;
  double porosity =
      0.30;  // of the generated fill, fill = porosity: Table 5's, 2D (by volume in 3D)
  // 2: disks in the plane (the paper's PFC2D); 3: spheres in space, a tube and a round plate of
  // diameter L, the cone measured in MeasureConfig::directions directions (docs/space3d.md).
  int dimensions = 2;
  double fill_height() const { return fill_height_m > 0 ? fill_height_m : cylinder_height_m; }
};

struct SolverConfig {
  double time_step_s = 0;  // 0: time_step_safety * stability limit
  double time_step_safety = 0.2;
  double min_steps_per_contact = 10;  // refuse a step resolving the shortest contact by fewer
  double blowup_speed_m_s = 0;        // a faster particle is a blow-up (0: automatic)
  double gravity_m_s2 = 9.81;
  double rest_speed_m_s = 5e-4;       // at rest when the fastest particle is slower than this
  double settle_time_limit_s = 0.05;  // before the lift
  double rest_time_limit_s = 0.5;     // after the lift
  double lift_time_limit_s = 0;       // 0: 2 H / V
  double check_interval_s = 1e-3;     // how often the rest criterion is checked
  unsigned long seed = 1;
};

struct MeasureConfig {
  double column_width_m = 0;  // 0: 2 d_max
  double fit_low = 0.15;      // flank points between these fractions of the heap height
  double fit_high = 0.85;
  int directions = 3;  // 3D: vertical planes through the cone's axis at 0, 360/K, ... degrees
};

// The virtual direct shear test (study/shear/shear_test.hpp): a box of width W and height H (both
// halves together, the shear plane at H / 2), the lid's servo and the shear. Zero lengths and
// speeds are derived (resolved_* below).
struct ShearConfig {
  double box_width_m = 0;           // W; 0: 30 d_max
  double box_height_m = 0;          // H, both halves; 0: 12 d_max
  double shear_speed_m_s = 0;       // 0: the speed of I = 5e-4 at the lowest normal stress
  double shear_displacement_m = 0;  // 0: 0.15 W
  std::vector<double> normal_stresses_pa = {100e3, 200e3, 300e3, 400e3};  // Figure 6
  double servo_gain_m_s_per_pa = 0;  // 0: automatic (lid_servo.hpp)
  double servo_max_speed_m_s = 0;    // 0: 10 x the shear speed
  double consolidation_time_limit_s = 0.05;
  double sample_count = 200;       // curve samples over the shear
  double residual_fraction = 0.2;  // the residual stress: mean over this last part of the shear
  bool operator==(const ShearConfig&) const = default;

  double resolved_box_width_m(double d_max_m) const {
    return box_width_m > 0 ? box_width_m : 30 * d_max_m;
  }
  double resolved_box_height_m(double d_max_m) const {
    return box_height_m > 0 ? box_height_m : 12 * d_max_m;
  }
  double resolved_shear_displacement_m(double d_max_m) const {
    return shear_displacement_m > 0 ? shear_displacement_m : 0.15 * resolved_box_width_m(d_max_m);
  }
};

struct TestConfig {
  std::string source = "(defaults)";  // the file it came from
  MaterialConfig material;
  PsdDef psd;
  TestGeometry test;
  SolverConfig solver;
  MeasureConfig measure;
  ShearConfig shear;
  // Where each key that was set came from ("file:line" or "--set"), for error messages.
  std::map<std::string, std::string> origin;

  // "file:line: key" for a key, or "key (default)" when it was not set.
  std::string where(const std::string& key) const;
};

// One "key=value" from the command line; the value is read as TOML (1e-5, "text", true), and a
// bare word that is not TOML is taken as a string.
struct Override {
  std::string key;
  std::string value;
};
Override parse_override(const std::string& text);  // throws ConfigError

// Reads a configuration file and applies overrides; validates; throws ConfigError.
TestConfig load_test_config(const std::string& path, const std::vector<Override>& overrides = {});
// The defaults with overrides applied (no file).
TestConfig default_test_config(const std::vector<Override>& overrides = {});

// Applies one key from TOML text, as a file line would ("psd.min", "20e-6").
void apply_key(TestConfig& config, const std::string& key, const std::string& toml_value,
               const std::string& origin);

void validate(const TestConfig& config);  // throws ConfigError naming the key

// A commented TOML file of every key with its default and unit.
std::string documented_defaults();
// Every key of a configuration, as a commented TOML file that loads back to the same values.
std::string to_toml(const TestConfig& config, const std::string& heading);

// All keys, "section.key".
std::vector<std::string> known_keys();

}  // namespace repose::study
