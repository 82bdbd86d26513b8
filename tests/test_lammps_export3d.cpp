// repose export lammps in space (test.dimensions = 3) and 3D dumps read back: the deck's spheres
// are the fill Repose generates for the seed, its walls are the round plate and the open tube
// that lifts, the rolling dashpot maps onto SDS's gamma_roll, and a cone written as a dump
// measures exactly as Repose measures it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "lammps_deck_words.hpp"
#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "study/aor/cone_measure.hpp"
#include "study/export/dump_measurement.hpp"
#include "study/export/lammps_deck.hpp"
#include "study/export/lammps_dump.hpp"
#include "synthetic_solid.hpp"
#include "tiny3d_config.hpp"

namespace repose::test {
namespace {

// How many times `what` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(LammpsExport3d, DataFileHoldsTheSpheresOfTheSeed) {
  const study::TestConfig c = tiny3d();
  const study::LammpsDeck deck = study::lammps_aor_deck(c);
  const study::AorFill fill = study::generate_fill(c, c.solver.seed);
  ASSERT_FALSE(fill.spheres.empty());
  EXPECT_EQ(deck.particles, fill.spheres.size());
  std::istringstream in(deck.data);
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  std::getline(in, line);  // the blank line after "Atoms # sphere"
  std::size_t k = 0;
  for (; std::getline(in, line) && !line.empty(); ++k) {
    ASSERT_LT(k, fill.spheres.size());
    std::istringstream s(line);
    long id = 0, type = 0;
    double diameter = 0, density = 0, x = 0, y = 0, z = 0;
    s >> id >> type >> diameter >> density >> x >> y >> z;
    EXPECT_EQ(id, static_cast<long>(k + 1));
    // 17 significant digits: the same doubles.
    EXPECT_EQ(diameter, 2 * fill.spheres[k].radius_m) << "sphere " << k;
    EXPECT_EQ(x, fill.spheres[k].position.x()) << "sphere " << k;
    EXPECT_EQ(y, fill.spheres[k].position.y()) << "sphere " << k;
    EXPECT_EQ(z, fill.spheres[k].position.z()) << "sphere " << k;
    EXPECT_EQ(density, c.material.density_kg_m3);
  }
  EXPECT_EQ(k, fill.spheres.size());
  // A 3D box that holds the fill, the plate and what rolls off it, and reaches a d_max below the
  // plate, where spheres leave it (are deleted).
  std::map<std::string, std::pair<double, double>> box;
  std::istringstream header(deck.data);
  while (std::getline(header, line) && line.rfind("Atoms", 0) != 0) {
    std::istringstream s(line);
    double lo = 0, hi = 0;
    std::string lo_name, hi_name;
    if (s >> lo >> hi >> lo_name >> hi_name) box[lo_name] = {lo, hi};
  }
  ASSERT_EQ(box.size(), 3u) << deck.data.substr(0, 400);
  EXPECT_EQ(box["zlo"].first, -fill.d_max_m);
  for (const char* axis : {"xlo", "ylo"}) {
    EXPECT_LT(box[axis].first, -0.5 * c.test.plate_width_m) << axis;
    EXPECT_GT(box[axis].second, 0.5 * c.test.plate_width_m) << axis;
  }
  for (const study::DepositedSphere& sphere : fill.spheres) {
    EXPECT_GT(sphere.position.z() - sphere.radius_m, 0.0);
    EXPECT_LT(sphere.position.z() + sphere.radius_m, box["zlo"].second);
    EXPECT_LT(std::hypot(sphere.position.x(), sphere.position.y()) + sphere.radius_m,
              0.5 * c.test.cylinder_diameter_m * (1 + 1e-12));
  }
  EXPECT_GT(box["zlo"].second, fill.wall_height_m);
}

TEST(LammpsExport3d, DeckHasTheRoundPlateTheLiftingTubeAndThePhases) {
  const study::TestConfig c = tiny3d();
  const study::LammpsDeck deck = study::lammps_aor_deck(c);
  const std::string& in = deck.input;
  EXPECT_EQ(occurrences(in, "dimension 3\n"), 1u);
  EXPECT_EQ(occurrences(in, "boundary f f f\n"), 1u);
  EXPECT_EQ(occurrences(in, "enforce2d"), 0u);
  EXPECT_EQ(occurrences(in, "density/disc"), 0u);
  EXPECT_EQ(occurrences(in, "fix integrate all nve/sphere\n"), 1u);
  EXPECT_EQ(occurrences(in, " vector 0 0 -1\n"), 1u);
  EXPECT_EQ(occurrences(in, "sqrt(vx*vx+vy*vy+vz*vz)"), 1u);
  EXPECT_EQ(occurrences(in, "variable top atom \"z+"), 1u);
  // The plate of diameter L, the tube of diameter D open at both ends, moving up.
  std::ostringstream plate, tube;
  plate.precision(10);
  tube.precision(10);
  const study::AorFill fill = study::generate_fill(c, c.solver.seed);
  double r_min = 1;
  for (const study::DepositedSphere& sphere : fill.spheres)
    r_min = std::min(r_min, sphere.radius_m);
  // The plate from -w (w = 0.01 r_min) to 0; the tube up to the fill's wall height.
  plate << "region plate cylinder z 0 0 " << 0.5 * c.test.plate_width_m << " " << -0.01 * r_min
        << " 0 side out units box\n";
  tube << "region cylinder cylinder z 0 0 " << 0.5 * c.test.cylinder_diameter_m << " 0 "
       << fill.wall_height_m << " side in open 1 open 2 units box move NULL NULL v_lift\n";
  EXPECT_EQ(occurrences(in, plate.str()), 1u) << in;
  EXPECT_EQ(occurrences(in, tube.str()), 1u) << in;
  EXPECT_EQ(occurrences(in, "wall/gran/region granular ${wall_model}"), 2u);
  EXPECT_EQ(occurrences(in, " halt "), 3u);        // settle, lift, rest
  EXPECT_EQ(occurrences(in, "delete_atoms"), 0u);  // the porosity fill is not trimmed
  EXPECT_EQ(occurrences(in, "write_dump all custom final.dump id x y z radius"), 1u);
  std::ostringstream dt;
  dt.precision(10);
  dt << "timestep " << deck.time_step_s;
  EXPECT_EQ(occurrences(in, dt.str()), 1u);
}

// SDS's gamma_roll (the word after k_roll) of a model's arguments.
double gamma_roll(const std::vector<std::string>& words) {
  for (std::size_t k = 0; k + 2 < words.size(); ++k) {
    if (words[k] == "sds") return std::stod(words[k + 2]);
  }
  ADD_FAILURE() << "no rolling sds in the model";
  return 0;
}

// The rolling dashpot: LAMMPS's SDS damps the rolling velocity Rbar (w1 - w2) x n and applies
// its force at the lever Rbar, so its torque per relative spin is gamma_roll Rbar^2, which must be
// Repose's eq. 14 C_r = eta_r sqrt(I_r k_r), k_r = ks Rbar^2, I_r of eq. 16, at the mean pair
// (Rbar = r/2 of the mean radius r, I_r = half the fill's mean I + m r^2; against a wall Rbar = r,
// I_r = the fill's mean I + m r^2), for disks (I = m r^2 / 2, t = 1 m) and for spheres (I = 2/5 m
// r^2).
TEST(LammpsExport3d, RollingDashpotMapsOntoGammaRollAtTheMeanPair) {
  struct Case {
    study::TestConfig config;
    bool sphere;
  };
  const std::vector<Case> cases = {
      {tiny3d({{"material.rolling_damping", "0.3"}}), true},
      {study::load_test_config(REPOSE_SOURCE_DIR "/bench/peers/aor_validation.toml",
                               {{"material.rolling_damping", "0.25"}}),
       false}};
  for (const Case& k : cases) {
    const study::TestConfig& c = k.config;
    const study::LammpsDeck deck = study::lammps_aor_deck(c);
    const study::AorFill fill = study::generate_fill(c, c.solver.seed);
    std::vector<double> radii;
    for (const auto& d : fill.disks) radii.push_back(d.radius_m);
    for (const auto& s : fill.spheres) radii.push_back(s.radius_m);
    double r_mean = 0, rolling_inertia = 0;
    for (double r : radii) {
      const double rho = c.material.density_kg_m3;
      const double m = k.sphere ? 4.0 / 3.0 * std::numbers::pi * r * r * r * rho
                                : std::numbers::pi * r * r * rho * c.material.thickness_m;
      const double inertia = (k.sphere ? 0.4 : 0.5) * m * r * r;
      r_mean += r;
      rolling_inertia += inertia + m * r * r;
    }
    r_mean /= static_cast<double>(radii.size());
    rolling_inertia /= static_cast<double>(radii.size());
    const double eta_r = c.material.contact.rolling_damping_ratio;
    for (bool wall : {false, true}) {
      const std::vector<std::string> words =
          model_words(deck.input, wall ? "wall_model" : "pair_model");
      ASSERT_EQ(words.size(), 15u) << "hooke ... rolling sds k_roll gamma_roll mu_r damping ...";
      const double ks = std::stod(words[5]);  // hooke kn eta tangential linear_history kt
      const double rbar = wall ? r_mean : 0.5 * r_mean;
      const double inertia_r = wall ? rolling_inertia : 0.5 * rolling_inertia;
      const double repose = eta_r * std::sqrt(inertia_r * ks * rbar * rbar);
      const double lammps = gamma_roll(words) * rbar * rbar;
      EXPECT_NEAR(lammps, repose, 1e-8 * repose)
          << (wall ? "wall" : "pair") << ", " << (k.sphere ? "spheres" : "disks");
    }
    bool warned = false;
    for (const std::string& w : deck.warnings) warned |= w.find("material.rolling_damping") == 0;
    EXPECT_TRUE(warned) << "one gamma_roll for all sizes is an approximation";
  }
}

// A dump of spheres, written by LAMMPS's `write_dump ... custom` with columns in another order, an
// earlier snapshot that must be skipped, and ids in another order.
std::string write_dump3(const std::vector<engine::Vec3>& x, const std::vector<double>& r,
                        const std::string& columns = "radius z vx y id x") {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("repose_test_lammps3_" + std::to_string(::getpid()) + ".dump"))
                               .string();
  std::ofstream out(path);
  out.precision(17);
  out << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n"
         "-1 1\nITEM: ATOMS id x y z radius\n1 0 0 0 1\n";
  out << "ITEM: TIMESTEP\n777\nITEM: NUMBER OF ATOMS\n"
      << x.size() << "\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: ATOMS " << columns
      << "\n";
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t i = (k * 7919) % x.size();  // a permutation (7919 is prime)
    out << r[i] << " " << x[i].z() << " 0 " << x[i].y() << " " << i + 1 << " " << x[i].x() << "\n";
  }
  return path;
}

TEST(LammpsDump3d, AConeReadBackMeasuresAsRepose) {
  const double plate = 8e-3, t = std::tan(30.0 * std::numbers::pi / 180);
  std::vector<engine::Vec3> x;
  std::vector<double> r;
  synthetic_solid([&](double px, double py) { return t * (0.5 * plate - std::hypot(px, py)); },
                  0.5 * plate, x, r);
  ASSERT_NE(x.size() % 7919, 0u);
  const std::string path = write_dump3(x, r);
  const study::DumpSnapshot s = study::read_last_dump_snapshot(path, 3);
  EXPECT_EQ(s.timestep, 777);
  ASSERT_EQ(s.id.size(), x.size());
  EXPECT_TRUE(s.position.empty());
  ASSERT_EQ(s.position3.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(s.id[i], static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(s.position3[i], x[i]) << "sphere " << i;
    EXPECT_EQ(s.radius[i], r[i]);
  }
  const study::ConeSettings settings{plate, 0, 0.15, 0.85, 3};
  const study::ConeMeasurement direct = study::measure_cone(x, r, settings);
  const study::ConeMeasurement read = study::measure_cone(s.position3, s.radius, settings);
  ASSERT_TRUE(read.combined.ok) << read.combined.problem;
  EXPECT_EQ(read.combined.aor_mean_deg, direct.combined.aor_mean_deg);
  EXPECT_EQ(read.cone.angle_deg, direct.cone.angle_deg);
  EXPECT_NEAR(read.combined.aor_mean_deg, 30.0, 2.0);  // the cone's angle

  // repose measure aor --dump's measurement: the same, as an AorResult whose result.csv columns
  // are a 3D run's.
  const study::AorResult pile =
      study::measure_dump_snapshot(tiny3d({{"test.plate_width", "8e-3"}}), s);
  EXPECT_EQ(pile.dimensions, 3);
  EXPECT_EQ(pile.particles_retained, x.size());
  EXPECT_EQ(pile.heap.aor_mean_deg, direct.combined.aor_mean_deg);
  EXPECT_EQ(pile.cone.angle_deg, direct.cone.angle_deg);
  ASSERT_EQ(pile.directions.size(), 3u);
  EXPECT_EQ(pile.directions[2].heap.aor_mean_deg, direct.directions[2].heap.aor_mean_deg);
  std::map<std::string, std::string> fields;
  for (const auto& [name, value] : study::space_fields(pile)) fields[name] = value;
  EXPECT_EQ(fields.count("aor_az120_deg"), 1u);
  EXPECT_EQ(fields.count("cone_aor_deg"), 1u);
  std::filesystem::remove(path);
}

TEST(LammpsDump3d, RefusesASphereDumpWithoutZNamingTheLine) {
  const std::string path = write_dump3({{0, 0, 1e-4}}, {1e-4}, "radius id x y");
  try {
    study::read_last_dump_snapshot(path, 3);
    ADD_FAILURE() << "a 3D dump without z was read";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":19: the ATOMS columns lack 'z'"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

// A dump of the other space is refused, naming the line: spheres (a non-zero z) read as disks,
// disks (every z 0) read as spheres; disks with a z column of zeros are read as disks.
TEST(LammpsDump3d, RefusesADumpOfTheOtherSpace) {
  const std::string spheres = write_dump3({{0, 0, 1e-4}, {2e-4, 0, 1e-4}}, {1e-4, 1e-4});
  try {
    study::read_last_dump_snapshot(spheres, 2);
    ADD_FAILURE() << "spheres were read as disks";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(spheres + ":20: z = 0.0001: a dump of spheres in space"),
              std::string::npos)
        << e.what();
  }
  const std::string disks = write_dump3({{0, 1e-4, 0}, {2e-4, 1e-4, 0}}, {1e-4, 1e-4});
  try {
    study::read_last_dump_snapshot(disks, 3);
    ADD_FAILURE() << "disks were read as spheres";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(disks + ":19: every atom of this snapshot lies at z = 0"),
              std::string::npos)
        << e.what();
  }
  // The same disks with their z of exact zeros are read in the plane.
  const study::DumpSnapshot read = study::read_last_dump_snapshot(disks, 2);
  ASSERT_EQ(read.position.size(), 2u);
  EXPECT_EQ(read.position[1], engine::Vec(2e-4, 1e-4));
  EXPECT_TRUE(read.position3.empty());
  std::filesystem::remove(spheres);
}

}  // namespace
}  // namespace repose::test
