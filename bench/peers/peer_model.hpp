// What the LAMMPS comparisons (peer_lift, peer_box) share: the contact model both codes can run
// identically, the Repose world of a set of deposited disks with it, and the LAMMPS data and input
// files of the same disks (every parameter mapped; see bench/peers/README.md). The data file and
// the granular model's arguments are study/export's, which `repose export lammps` writes too.
//
// One normal stiffness kn for every contact (Repose's StiffnessInput::direct; kn = t E* = 1e7 N/m,
// the value of A E*/L for two equal disks of unit thickness), ks = kn / 1.5, no van der Waals
// (LAMMPS's granular styles have no Hamaker law).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "engine/time_step.hpp"
#include "engine/world.hpp"
#include "study/aor/packing.hpp"
#include "study/export/lammps_data.hpp"
#include "study/export/lammps_granular.hpp"

namespace repose::peers {

inline constexpr double kDensity = 1000;         // kg/m^3
inline constexpr double kNormal = 1e7;           // kn, N/m
inline constexpr double kShear = kNormal / 1.5;  // ks, N/m
inline constexpr double kDampingRatio = 0.2;     // beta of the normal dashpot
inline constexpr double kFriction = 0.5;         // mu, also for walls
inline constexpr double kRolling = 0.5;          // mu_r, also for walls

// The Repose world of the disks with the peer contact model, its walls, and a time step of 0.2 x
// the stability limit.
inline engine::WorldDef peer_world(const std::vector<study::DepositedDisk>& disks,
                                   std::vector<engine::WallDef> walls) {
  engine::WorldDef def;
  def.mass_model = engine::MassModel::disk;
  def.thickness_m = 1.0;
  def.contact.stiffness_input = engine::StiffnessInput::direct;
  def.contact.normal_stiffness_n_per_m = kNormal;
  def.contact.shear_stiffness_n_per_m = kShear;
  def.contact.normal_damping_ratio = kDampingRatio;
  def.contact.friction = def.contact.wall_friction = kFriction;
  def.contact.rolling_resistance = def.contact.wall_rolling_resistance = kRolling;
  def.contact.hamaker_j = 0;
  def.walls = std::move(walls);
  for (const auto& disk : disks) {
    engine::ParticleDef p;
    p.position = disk.position;
    p.radius_m = disk.radius_m;
    p.density_kg_m3 = kDensity;
    def.particles.push_back(p);
  }
  def.time_step_s = 0.2 * engine::stability_limit(def).time_step_s;
  return def;
}

// The LAMMPS side: NAME.data (the same disks: diameter and density per atom, z = 0, in the box
// x_lo..x_hi, y_lo..y_hi) and in.NAME (the model, WALL_FIXES: the walls as fix wall/gran lines
// using ${model}, the time step and STEPS steps). Returns false if a file could not be written.
inline bool write_lammps_case(const std::string& dir, const std::string& name,
                              const std::vector<study::DepositedDisk>& disks, double x_lo,
                              double x_hi, double y_lo, double y_hi, const std::string& wall_fixes,
                              double dt_s, long steps) {
  double r_min = 1, mean_mass = 0;
  for (const auto& disk : disks) {
    r_min = std::min(r_min, disk.radius_m);
    mean_mass += kDensity * std::numbers::pi * disk.radius_m * disk.radius_m;
  }
  mean_mass /= static_cast<double>(disks.size());
  {
    std::ofstream data(dir + "/" + name + ".data");
    data << study::lammps_data_file(
        "Repose peer " + name + ": " + std::to_string(disks.size()) + " disks", disks, kDensity,
        {x_lo, x_hi, y_lo, y_hi});
    if (!data.flush()) return false;
  }
  // Damping: Repose's dashpot is 2 beta sqrt(m_eff kn) per contact; LAMMPS's mass_velocity
  // damping is eta_n0 m_eff, one eta_n0 for all contacts, set at the mean pair (m_eff = m / 2).
  study::LammpsGranular model;
  model.kn_n_per_m = kNormal;
  model.eta_n0_per_s = study::mass_velocity_damping_per_s(kDampingRatio, kNormal, 0.5 * mean_mass);
  model.kt_n_per_m = model.k_roll_n_per_m = kShear;
  model.friction = kFriction;
  model.rolling_resistance = kRolling;
  std::ofstream in(dir + "/in." + name);
  in.precision(10);
  in << "# LAMMPS side of Repose's peer " << name << " (generated; see bench/peers/README.md)\n"
     << "units si\ndimension 2\natom_style sphere\nboundary f f p\n"
     << "comm_modify vel yes\nread_data " << name << ".data\n"
     << "set group all density/disc " << kDensity << "  # m = rho pi r^2 (t = 1 m), as Repose\n"
     << "# hooke kn eta_n0 | linear_history kt (= ks) xgammat (0: no shear dashpot) mu |\n"
     << "# sds k_roll (= ks: torque = Rbar k_roll Rbar theta = ks Rbar^2 theta) gamma 0 mu_r\n"
     << "variable model string \"" << study::granular_arguments(model) << "\"\n"
     << "pair_style granular\npair_coeff * * ${model}\n"
     << wall_fixes << "fix gravity all gravity 9.81 vector 0 -1 0\n"
     << "fix integrate all nve/sphere disc\nfix flat all enforce2d\n"
     << "neighbor " << 0.2 * r_min << " bin  # Repose's skin: 0.2 r_min\n"
     << "neigh_modify delay 0 every 1 check yes\n"
     << "timestep " << dt_s << "\nthermo " << steps << "\nrun " << steps << "\n";
  return static_cast<bool>(in.flush());
}

// Runs STEPS steps of the world on one thread and prints, on one line, its disks, the time step,
// the wall time, particle-steps per second and nanoseconds per particle-step (the line the
// scripts read); returns the world as it ended.
inline engine::World run_and_report(const engine::WorldDef& def, long steps) {
  engine::World world(def);
  const auto start = std::chrono::steady_clock::now();
  world.run(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double particle_steps =
      static_cast<double>(steps) * static_cast<double>(world.particle_count());
  std::printf("repose: %zu disks, %ld steps of %.4g s in %.3f s: %.4g particle-steps/s, %.1f ns\n",
              world.particle_count(), steps, def.time_step_s, seconds, particle_steps / seconds,
              seconds * 1e9 / particle_steps);
  // Which code evaluated the contacts (REPOSE_VECTOR_PATH forces one: engine/vector_path.hpp).
  std::fprintf(stderr, "vector path %s\n", engine::to_string(world.vector_path()));
  return world;
}

}  // namespace repose::peers
