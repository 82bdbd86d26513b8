// Scenario 1 of the speed comparison with LAMMPS (bench/peers/lammps_lift.sh): the paper's
// cylinder (D = 2 mm) filled to 6 mm with 20-100 um disks by drop-and-roll deposition (about
// 3,000), both cylinder walls lifted at 6 mm/s, Table 5's friction and rolling resistance.
//
//   peer_lift OUTDIR STEPS
//
// Writes OUTDIR/lift.data (the same disks for LAMMPS) and OUTDIR/in.lift (the LAMMPS input with
// every parameter mapped, see the comments in it and bench/peers/README.md), then runs the same
// STEPS steps in Repose on one thread and prints its particle-steps per second.
//
// The comparison uses what both codes can do identically: one normal stiffness kn for every
// contact (Repose's StiffnessInput::direct; kn = t E* = 1e7 N/m, the value of A E*/L for two
// equal disks of unit thickness), ks = kn / 1.5, no van der Waals (LAMMPS's granular styles have
// no Hamaker law).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "engine/time_step.hpp"
#include "engine/world.hpp"
#include "study/packing.hpp"
#include "study/psd.hpp"

int main(int argc, char** argv) {
  using repose::engine::Vec;
  if (argc != 3) {
    std::fprintf(stderr, "usage: peer_lift OUTDIR STEPS\n");
    return 2;
  }
  const std::string out = argv[1];
  const long steps = std::stol(argv[2]);
  const double d = 2e-3, h = 6e-3, l = 4e-3, v = 6e-3;  // Figure 9
  const double rho = 1000, kn = 1e7, ks = kn / 1.5, beta = 0.2, mu = 0.5, mu_r = 0.5;

  repose::study::PsdDef psd;  // uniform 20-100 um by number
  psd.min_m = 20e-6;
  psd.max_m = 100e-6;
  repose::study::PsdSampler sampler(psd, 7);
  std::vector<double> radii(4500);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, -0.5 * d, 0.5 * d, 0.0, h, [&sampler] { return sampler.uniform01(); });

  repose::engine::WorldDef def;
  def.mass_model = repose::engine::MassModel::disk;
  def.thickness_m = 1.0;
  def.contact.stiffness_input = repose::engine::StiffnessInput::direct;
  def.contact.normal_stiffness_n_per_m = kn;
  def.contact.shear_stiffness_n_per_m = ks;
  def.contact.normal_damping_ratio = beta;
  def.contact.friction = def.contact.wall_friction = mu;
  def.contact.rolling_resistance = def.contact.wall_rolling_resistance = mu_r;
  def.contact.hamaker_j = 0;
  def.walls = {{"plate", Vec(-0.5 * l, 0), Vec(0.5 * l, 0), Vec(0, 0)},
               {"cylinder_left", Vec(-0.5 * d, 0), Vec(-0.5 * d, h), Vec(0, v)},
               {"cylinder_right", Vec(0.5 * d, 0), Vec(0.5 * d, h), Vec(0, v)}};
  double r_min = 1, mean_mass = 0;
  for (const auto& disk : disks) {
    repose::engine::ParticleDef p;
    p.position = disk.position;
    p.radius_m = disk.radius_m;
    p.density_kg_m3 = rho;
    def.particles.push_back(p);
    r_min = std::min(r_min, disk.radius_m);
    mean_mass += rho * std::numbers::pi * disk.radius_m * disk.radius_m;
  }
  mean_mass /= static_cast<double>(disks.size());
  const double dt = 0.2 * repose::engine::stability_limit(def).time_step_s;
  def.time_step_s = dt;

  // LAMMPS: the same disks, diameter and density per atom, z = 0.
  {
    std::ofstream data(out + "/lift.data");
    data << "Repose peer_lift: " << disks.size() << " disks 20-100 um\n\n"
         << disks.size() << " atoms\n1 atom types\n\n-0.0025 0.0025 xlo xhi\n"
         << "-0.0005 0.0075 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
    data.precision(17);
    for (std::size_t i = 0; i < disks.size(); ++i) {
      data << i + 1 << " 1 " << 2 * disks[i].radius_m << " " << rho << " " << disks[i].position.x()
           << " " << disks[i].position.y() << " 0\n";
    }
  }
  // Damping: Repose's dashpot is 2 beta sqrt(m_eff kn) per contact; LAMMPS's mass_velocity
  // damping is eta_n0 m_eff, one eta_n0 for all contacts: 2 beta sqrt(kn / m_eff) at the mean
  // disk pair (m_eff = m / 2).
  const double eta = 2 * beta * std::sqrt(kn / (0.5 * mean_mass));
  {
    std::ofstream in(out + "/in.lift");
    in.precision(10);
    in << "# LAMMPS side of Repose's peer_lift (generated; see bench/peers/README.md)\n"
       << "units si\ndimension 2\natom_style sphere\nboundary f f p\n"
       << "comm_modify vel yes\nread_data lift.data\n"
       << "set group all density/disc " << rho << "  # m = rho pi r^2 (t = 1 m), as Repose\n"
       << "# hooke kn eta_n0 | linear_history kt (= ks) xgammat (0: no shear dashpot) mu |\n"
       << "# sds k_roll (= ks: torque = Rbar k_roll Rbar theta = ks Rbar^2 theta) gamma 0 mu_r\n"
       << "variable model string \"hooke " << kn << " " << eta << " tangential linear_history "
       << ks << " 0 " << mu << " rolling sds " << ks << " 0 " << mu_r
       << " damping mass_velocity\"\n"
       << "pair_style granular\npair_coeff * * ${model}\n"
       << "fix plate all wall/gran granular ${model} yplane 0 NULL\n"
       << "fix cylinder all wall/gran granular ${model} xplane " << -0.5 * d << " " << 0.5 * d
       << " shear y " << v << "  # the walls move along themselves: the lift\n"
       << "fix gravity all gravity 9.81 vector 0 -1 0\n"
       << "fix integrate all nve/sphere disc\nfix flat all enforce2d\n"
       << "neighbor " << 0.2 * r_min << " bin  # Repose's skin: 0.2 r_min\n"
       << "neigh_modify delay 0 every 1 check yes\n"
       << "timestep " << dt << "\nthermo " << steps << "\nrun " << steps << "\n";
  }

  repose::engine::World world(def);
  const auto start = std::chrono::steady_clock::now();
  world.run(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("repose: %zu disks, %ld steps of %.4g s in %.3f s: %.4g particle-steps/s\n",
              world.particle_count(), steps, dt, seconds,
              static_cast<double>(steps) * static_cast<double>(disks.size()) / seconds);
  // The trajectory's fingerprint (stderr), to check that a faster build moves the same disks.
  std::fprintf(stderr, "state hash %016llx\n", static_cast<unsigned long long>(world.state_hash()));
  return 0;
}
