// The scaling comparison with LAMMPS (bench/peers/lammps_box.sh): a settling box of N disks of
// 20-100 um (drop-and-roll deposit about 2 mm high, as wide as that takes: N = 3,000 fill 2 mm,
// the box of bench_scenarios' BM_SettlingBox), a floor and two side walls, the peer contact model
// of peer_model.hpp. Both codes run STEPS steps from the deposit.
//
//   peer_box OUTDIR N STEPS
//
// Writes OUTDIR/box.data and OUTDIR/in.box for LAMMPS, then runs the same steps in Repose on one
// thread and prints its particle-steps per second and nanoseconds per particle-step.
#include <cstdio>
#include <string>

#include "bench/peers/peer_model.hpp"
#include "study/aor/psd.hpp"

int main(int argc, char** argv) {
  using repose::engine::Vec;
  if (argc != 4) {
    std::fprintf(stderr, "usage: peer_box OUTDIR N STEPS\n");
    return 2;
  }
  const std::string out = argv[1];
  const auto count = static_cast<std::size_t>(std::stol(argv[2]));
  const long steps = std::stol(argv[3]);
  if (count < 10 || steps < 1) {
    std::fprintf(stderr, "peer_box: N must be at least 10 and STEPS at least 1\n");
    return 2;
  }
  repose::study::PsdDef psd;  // uniform 20-100 um by number
  psd.min_m = 20e-6;
  psd.max_m = 100e-6;
  repose::study::PsdSampler sampler(psd, 42);
  std::vector<double> radii(count);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const double width = 2e-3 * static_cast<double>(count) / 3000.0, height = 0.01;  // m
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, 0.0, width, 0.0, 1.0, [&sampler] { return sampler.uniform01(); });

  const repose::engine::WorldDef def =
      repose::peers::peer_world(disks, {{"floor", Vec(0, 0), Vec(width, 0), Vec(0, 0)},
                                        {"left", Vec(0, 0), Vec(0, height), Vec(0, 0)},
                                        {"right", Vec(width, 0), Vec(width, height), Vec(0, 0)}});
  const std::string walls =
      "fix floor all wall/gran granular ${model} yplane 0 NULL\n"
      "fix sides all wall/gran granular ${model} xplane 0 " +
      std::to_string(width) + "\n";
  if (!repose::peers::write_lammps_case(out, "box", disks, -0.0005, width + 0.0005, -0.0005,
                                        height + 0.0005, walls, def.time_step_s, steps)) {
    std::fprintf(stderr, "peer_box: cannot write the LAMMPS files in %s\n", out.c_str());
    return 2;
  }

  repose::peers::run_and_report(def, steps);
  return 0;
}
