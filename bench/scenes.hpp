// The benchmark scenes that bench_scenarios and bench_paths share: the lift of the paper's AOR test
// and settling boxes of any size (see bench_scenarios.cpp for what they are).
#pragma once

#include <unistd.h>

#include <fstream>
#include <vector>

#include "engine/definitions.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"
#include "study/aor/test_config.hpp"

namespace repose::bench {

using repose::engine::Vec;

// Resident set size (bytes) from /proc/self/statm.
inline double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

inline repose::engine::WorldDef with_disks(const repose::study::TestConfig& c,
                                           const std::vector<repose::study::DepositedDisk>& disks) {
  repose::engine::WorldDef def;
  def.mass_model = c.material.mass_model;
  def.thickness_m = c.material.thickness_m;
  def.gravity = Vec(0, -c.solver.gravity_m_s2);
  def.contact = c.material.contact;
  def.damping = c.material.damping;
  def.time_step_safety = c.solver.time_step_safety;
  for (const auto& d : disks) {
    repose::engine::ParticleDef p;
    p.position = d.position;
    p.radius_m = d.radius_m;
    p.density_kg_m3 = c.material.density_kg_m3;
    def.particles.push_back(p);
  }
  return def;
}

// The paper's cylinder filled by deposition, its walls moving up at the lift speed.
inline repose::engine::WorldDef lift_world(double psd_max_m) {
  repose::study::TestConfig c =
      repose::study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  c.psd.max_m = psd_max_m;
  repose::study::PsdSampler sampler(c.psd, 7);
  const double d = c.test.cylinder_diameter_m, h = c.test.fill_height();
  // 1.5 x the disks that fill the cylinder at a packing fraction of 0.8 (the rest are not placed).
  const double mean_d2 =
      (c.psd.min_m * c.psd.min_m + c.psd.min_m * c.psd.max_m + c.psd.max_m * c.psd.max_m) /
      3;  // uniform by number
  std::vector<double> radii(static_cast<std::size_t>(1.5 * 0.8 * d * h / (0.785398 * mean_d2)));
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, -0.5 * d, 0.5 * d, 0.0, h, [&sampler] { return sampler.uniform01(); });
  repose::engine::WorldDef def = with_disks(c, disks);
  const double l = c.test.plate_width_m, v = c.test.lift_speed_m_s;
  def.walls = {{"plate", Vec(-0.5 * l, 0), Vec(0.5 * l, 0), Vec(0, 0)},
               {"cylinder_left", Vec(-0.5 * d, 0), Vec(-0.5 * d, h), Vec(0, v)},
               {"cylinder_right", Vec(0.5 * d, 0), Vec(0.5 * d, h), Vec(0, v)}};
  def.deletion_height_m = -2 * psd_max_m;
  return def;
}

// A box of `count` disks of 20-100 um, as wide as keeps the fill about 2 mm high.
inline repose::engine::WorldDef settling_box(std::size_t count) {
  repose::study::TestConfig c =
      repose::study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  repose::study::PsdSampler sampler(c.psd, 42);
  std::vector<double> radii(count);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const double width = 2e-3 * static_cast<double>(count) / 3000.0;
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, 0.0, width, 0.0, 1.0, [&sampler] { return sampler.uniform01(); });
  repose::engine::WorldDef def = with_disks(c, disks);
  def.walls = {{"floor", Vec(0, 0), Vec(width, 0), Vec(0, 0)},
               {"left", Vec(0, 0), Vec(0, 0.01), Vec(0, 0)},
               {"right", Vec(width, 0), Vec(width, 0.01), Vec(0, 0)}};
  return def;
}

}  // namespace repose::bench
