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
// The contact model and the LAMMPS files: peer_model.hpp.
#include <cstdio>
#include <string>

#include "bench/peers/peer_model.hpp"
#include "study/aor/psd.hpp"

int main(int argc, char** argv) {
  using repose::engine::Vec;
  if (argc != 3) {
    std::fprintf(stderr, "usage: peer_lift OUTDIR STEPS\n");
    return 2;
  }
  const std::string out = argv[1];
  const long steps = std::stol(argv[2]);
  const double d = 2e-3, h = 6e-3, l = 4e-3, v = 6e-3;  // Figure 9
  repose::study::PsdDef psd;                            // uniform 20-100 um by number
  psd.min_m = 20e-6;
  psd.max_m = 100e-6;
  repose::study::PsdSampler sampler(psd, 7);
  std::vector<double> radii(4500);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, -0.5 * d, 0.5 * d, 0.0, h, [&sampler] { return sampler.uniform01(); });

  const repose::engine::WorldDef def = repose::peers::peer_world(
      disks, {{"plate", Vec(-0.5 * l, 0), Vec(0.5 * l, 0), Vec(0, 0)},
              {"cylinder_left", Vec(-0.5 * d, 0), Vec(-0.5 * d, h), Vec(0, v)},
              {"cylinder_right", Vec(0.5 * d, 0), Vec(0.5 * d, h), Vec(0, v)}});
  std::string walls = "fix plate all wall/gran granular ${model} yplane 0 NULL\n";
  walls += "fix cylinder all wall/gran granular ${model} xplane " + std::to_string(-0.5 * d) + " " +
           std::to_string(0.5 * d) + " shear y " + std::to_string(v) +
           "  # the walls move along themselves: the lift\n";
  if (!repose::peers::write_lammps_case(out, "lift", disks, -0.0025, 0.0025, -0.0005, 0.0075, walls,
                                        def.time_step_s, steps)) {
    std::fprintf(stderr, "peer_lift: cannot write the LAMMPS files in %s\n", out.c_str());
    return 2;
  }

  const repose::engine::World world = repose::peers::run_and_report(def, steps);
  // The trajectory's fingerprint (stderr), to check that a faster build moves the same disks.
  std::fprintf(stderr, "state hash %016llx\n", static_cast<unsigned long long>(world.state_hash()));
  return 0;
}
