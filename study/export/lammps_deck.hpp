// `repose export lammps`: the AOR test of a configuration as a LAMMPS input deck and data file
// (LAMMPS 29 Sep 2021, Debian's lammps package; see docs/validation.md).
//
// The deck runs the same test as run_aor_test (aor_test.hpp):
//   fill    - the same disks for the seed (generate_fill: after the deposit, before the settle),
//             in aor.data;
//   walls   - the plate and the two cylinder walls as finite thin blocks (fix wall/gran/region on
//             regions with `side out`, the disks being outside the blocks), so that the walls end
//             and the lifted cylinder leaves the heap; the cylinder's regions move with a variable;
//   settle  - until the fastest disk is slower than solver.rest_speed (fix halt, checked every
//             solver.check_interval) or solver.settle_time_limit; the dense fill is then trimmed
//             to the fill height (delete_atoms of the disks whose top is above it);
//   lift    - the walls rise at test.lift_speed until their lower ends are a d_max above the
//             highest disk top (fix halt), or solver.lift_time_limit (0: 2 H / V); then they stop;
//   rest    - the rest check again, up to solver.rest_time_limit;
//   output  - final.dump: id x y radius of every disk (`repose measure aor --dump`).
// In space (test.dimensions = 3) the deck is 3D: the spheres of the porosity fill in aor.data,
// the round plate a thin solid disk (region cylinder, side out) and the tube the lateral surface
// of an open cylinder (side in, open ends) that moves up; final.dump has id x y z radius.
// Disks falling below -d_max leave the box and are dropped (thermo_modify lost ignore), as Repose
// deletes them. Each phase runs whole check intervals, as Repose's does.
//
// The contact law is mapped as bench/peers/README.md does (lammps_granular.hpp), Hertz-Mindlin
// as lammps_hertz_mindlin.hpp does. What LAMMPS cannot run is refused with ConfigError naming the
// key: van der Waals (material.hamaker > 0), Cundall local damping, global damping; under
// Hertz-Mindlin the rolling damping of rrlinear and epsd, the cdt rolling model and a restitution
// below 0.114. What it runs
// approximately is said in LammpsDeck::warnings (and in the deck's comments): for the linear law
// one normal stiffness and one damping constant for every pair (normal, and rolling as SDS's
// gamma_roll), where Repose's depend on the pair's sizes; for Hertz-Mindlin a constant rolling
// stiffness, and the Coulomb limits on the total normal force.
#pragma once

#include <string>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::study {

inline constexpr const char* kLammpsInputFile = "in.aor";
inline constexpr const char* kLammpsDataFile = "aor.data";
inline constexpr const char* kLammpsDumpFile = "final.dump";

struct LammpsDeck {
  std::string input;  // in.aor
  std::string data;   // aor.data
  std::vector<std::string> warnings;
  std::size_t particles = 0;  // disks (spheres in 3D) in the data file
  double time_step_s = 0;     // Repose's time step for this configuration
};

// The deck of config's test for config.solver.seed. Throws ConfigError for what cannot be mapped
// or a configuration run_aor_test would refuse.
LammpsDeck lammps_aor_deck(const TestConfig& config);

}  // namespace repose::study
