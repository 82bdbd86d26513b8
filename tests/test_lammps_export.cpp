// repose export lammps and reading LAMMPS dumps back: the deck's disks are the fill Repose
// generates for the seed, what LAMMPS cannot run is refused naming its key, the contact law's
// coefficients map to Repose's, and a heap written as a dump measures exactly as Repose measures
// it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <numeric>
#include <sstream>

#include "lammps_deck_words.hpp"
#include "scaled_aor_config.hpp"
#include "study/aor/aor_measure.hpp"
#include "study/aor/aor_test.hpp"
#include "study/export/lammps_deck.hpp"
#include "study/export/lammps_dump.hpp"
#include "study/export/lammps_granular.hpp"
#include "synthetic_heap.hpp"

namespace repose::test {
namespace {

using engine::Vec;

struct DataAtom {
  double diameter, density, x, y;
};

// The atoms of a data file written by lammps_data_file, and its atom count line.
std::vector<DataAtom> data_atoms(const std::string& data, std::size_t& count) {
  std::istringstream in(data);
  std::string line;
  std::vector<DataAtom> atoms;
  bool in_atoms = false;
  while (std::getline(in, line)) {
    if (line.find(" atoms") != std::string::npos && !in_atoms) {
      count = std::stoul(line);
    } else if (line.rfind("Atoms", 0) == 0) {
      in_atoms = true;
    } else if (in_atoms && !line.empty()) {
      std::istringstream s(line);
      long id = 0, type = 0;
      DataAtom a{};
      double z = 0;
      s >> id >> type >> a.diameter >> a.density >> a.x >> a.y >> z;
      EXPECT_EQ(static_cast<std::size_t>(id), atoms.size() + 1);
      atoms.push_back(a);
    }
  }
  return atoms;
}

TEST(LammpsExport, DataFileHoldsTheFillOfTheSeed) {
  for (unsigned long seed : {1ul, 2ul}) {
    study::TestConfig c = scaled({{"material.hamaker", "0"}});
    c.solver.seed = seed;
    const study::LammpsDeck deck = study::lammps_aor_deck(c);
    const study::AorFill fill = study::generate_fill(c, seed);
    std::size_t count = 0;
    const std::vector<DataAtom> atoms = data_atoms(deck.data, count);
    ASSERT_EQ(count, fill.disks.size());
    ASSERT_EQ(atoms.size(), fill.disks.size());
    EXPECT_EQ(deck.particles, fill.disks.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      // 17 significant digits: the same doubles.
      EXPECT_EQ(atoms[i].diameter, 2 * fill.disks[i].radius_m) << "disk " << i;
      EXPECT_EQ(atoms[i].x, fill.disks[i].position.x()) << "disk " << i;
      EXPECT_EQ(atoms[i].y, fill.disks[i].position.y()) << "disk " << i;
      EXPECT_EQ(atoms[i].density, c.material.density_kg_m3);
    }
  }
}

TEST(LammpsExport, DeckHasFiniteLiftingWallsAndThePhases) {
  const study::LammpsDeck deck = study::lammps_aor_deck(scaled({{"material.hamaker", "0"}}));
  auto occurrences = [&deck](const std::string& what) {
    std::size_t n = 0;
    for (auto at = deck.input.find(what); at != std::string::npos;
         at = deck.input.find(what, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(occurrences("wall/gran/region granular ${wall_model}"), 3u);
  EXPECT_EQ(occurrences("side out units box move NULL v_lift NULL"), 2u);  // the cylinder's walls
  EXPECT_EQ(occurrences(" halt "), 3u);                                    // settle, lift, rest
  EXPECT_EQ(occurrences("delete_atoms group above"), 1u);                  // the dense fill's trim
  EXPECT_EQ(occurrences("write_dump all custom final.dump id x y radius"), 1u);
  // The time step is Repose's.
  std::ostringstream dt;
  dt.precision(10);
  dt << "timestep " << deck.time_step_s;
  EXPECT_EQ(occurrences(dt.str()), 1u);
}

TEST(LammpsExport, RefusesVanDerWaalsNamingTheKey) {
  const study::TestConfig c = scaled({{"material.hamaker", "6.5e-20"}});
  try {
    study::lammps_aor_deck(c);
    FAIL() << "a configuration with van der Waals was exported";
  } catch (const study::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test: material.hamaker = 6.5e-20"), std::string::npos) << m;
    EXPECT_NE(m.find("no van der Waals"), std::string::npos) << m;
  }
  // (The linear law's rolling dashpot is exported: test_lammps_export3d.cpp.)
  for (const char* key : {"material.local_damping", "material.global_damping"}) {
    try {
      study::lammps_aor_deck(scaled({{"material.hamaker", "0"}, {key, "0.3"}}));
      ADD_FAILURE() << key << " > 0 was exported";
    } catch (const study::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// The dashpots LAMMPS computes from the exported coefficients are Repose's at the mean pair of the
// fill (m_eff = m / 2 of the mean disk mass): normal eta_n0 m_eff = 2 beta_n sqrt(m_eff kn), shear
// xgammat eta_n0 m_eff = 2 beta_s sqrt(m_eff ks); the springs are the direct stiffnesses.
TEST(LammpsExport, DashpotsMatchReposeAtTheMeanPair) {
  const study::TestConfig c = study::load_test_config(
      REPOSE_SOURCE_DIR "/bench/peers/aor_validation.toml", {{"material.shear_damping", "0.1"}});
  const study::LammpsDeck deck = study::lammps_aor_deck(c);
  const std::string tag = "variable pair_model string \"hooke ";
  const auto at = deck.input.find(tag);
  ASSERT_NE(at, std::string::npos) << deck.input;
  std::istringstream s(deck.input.substr(at + tag.size()));
  double kn = 0, eta = 0, kt = 0, xgammat = 0;
  std::string tangential, linear_history;
  s >> kn >> eta >> tangential >> linear_history >> kt >> xgammat;
  EXPECT_EQ(kn, 1e5);
  EXPECT_NEAR(kt, 1e5 / 1.5, 1e-4);
  double mass = 0;
  const study::AorFill fill = study::generate_fill(c, c.solver.seed);
  for (const auto& d : fill.disks) mass += 1000.0 * std::numbers::pi * d.radius_m * d.radius_m;
  const double m_eff = 0.5 * mass / static_cast<double>(fill.disks.size());
  const double normal = 2 * 0.2 * std::sqrt(m_eff * 1e5), shear = 2 * 0.1 * std::sqrt(m_eff * kt);
  EXPECT_NEAR(eta * m_eff, normal, 1e-9 * normal);  // ten significant digits in the deck
  EXPECT_NEAR(xgammat * eta * m_eff, shear, 1e-9 * shear);
  EXPECT_EQ(deck.warnings.size(), 1u) << "direct stiffnesses: only the damping is approximate";
}

// LAMMPS's tsuji fit (doc/src/pair_granular.rst, 29 Sep 2021): eta_n = alpha sqrt(m* k_n),
// k_n = 4/3 E* a.
double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

// A Hertz-Mindlin configuration with walls of another material.
study::TestConfig hertz_config(std::vector<std::pair<std::string, std::string>> more = {}) {
  std::vector<std::pair<std::string, std::string>> keys = {
      {"material.hamaker", "0"},
      {"material.contact_law", "hertz_mindlin"},
      {"material.mass_model", "sphere"},
      {"material.youngs_modulus", "2e6"},
      {"material.poisson_ratio", "0.25"},
      {"material.restitution", "0.5"},
      {"material.wall_youngs_modulus", "7e6"},
      {"material.wall_poisson_ratio", "0.35"},
      {"material.wall_restitution", "0.8"},
      {"material.friction", "0.45"},
      {"material.wall_friction", "0.3"},
      {"material.rolling_resistance", "0.2"},
      {"material.wall_rolling_resistance", "0.1"}};
  keys.insert(keys.end(), more.begin(), more.end());
  return scaled(keys);
}

// Every word of the Hertz-Mindlin pair_coeff and wall arguments, from E, nu and e computed here:
// E* and G* of Mindlin (docs/contact_laws.md), Repose's dashpot sqrt(5) |beta| sqrt(k_n m*) =
// LAMMPS's alpha(e_L) sqrt(k_n m*), xgammat = c_t / c_n = sqrt(S_t / S_n), the wall's nu = 0 and
// E = 2 E* (fix wall/gran's E* = E / (2 (1 - nu))), k_roll = k_r / R*^2 = S_t at the overlap of
// a mean sphere under its own weight.
TEST(LammpsExport, HertzMindlinMapsToHertzMaterialMindlinAndTsuji) {
  const study::TestConfig c = hertz_config();
  const study::LammpsDeck deck = study::lammps_aor_deck(c);
  const study::AorFill fill = study::generate_fill(c, c.solver.seed);
  double r_sum = 0, m_sum = 0;
  for (const auto& d : fill.disks) {
    r_sum += d.radius_m;
    m_sum += 4.0 / 3.0 * std::numbers::pi * std::pow(d.radius_m, 3) * 1000.0;
  }
  const double r = r_sum / static_cast<double>(fill.disks.size());
  const double m = m_sum / static_cast<double>(fill.disks.size());
  const double e = 2e6, nu = 0.25, ew = 7e6, nuw = 0.35;
  struct Expected {
    double e_star, g_star, r_star, restitution, mu, mu_r;
  };
  const Expected pair{
      1 / (2 * (1 - nu * nu) / e), 1 / (4 * (2 - nu) * (1 + nu) / e), r / 2, 0.5, 0.45, 0.2};
  const Expected wall{1 / ((1 - nu * nu) / e + (1 - nuw * nuw) / ew),
                      1 / (2 * (2 - nu) * (1 + nu) / e + 2 * (2 - nuw) * (1 + nuw) / ew),
                      r,
                      0.8,
                      0.3,
                      0.1};
  for (const bool is_wall : {false, true}) {
    const Expected& x = is_wall ? wall : pair;
    const std::vector<std::string> w =
        model_words(deck.input, is_wall ? "wall_model" : "pair_model");
    ASSERT_EQ(w.size(), 16u) << deck.input;
    auto near = [](const std::string& word, double want) {
      EXPECT_NEAR(std::stod(word), want, 1e-9 * std::abs(want)) << word;
    };
    EXPECT_EQ(w[0], "hertz/material");
    if (is_wall) {
      near(w[1], 2 * x.e_star);
      EXPECT_EQ(w[3], "0");
      near(w[6], 8 * x.g_star);
    } else {
      EXPECT_EQ(w[1], "2000000");
      EXPECT_EQ(w[3], "0.25");
      EXPECT_EQ(w[6], "NULL");
    }
    const double log_e = std::log(x.restitution);
    const double alpha =
        std::sqrt(5.0) * -log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
    EXPECT_NEAR(tsuji_alpha(std::stod(w[2])), alpha, 1e-8) << w[2];
    EXPECT_EQ(w[4], "tangential");
    EXPECT_EQ(w[5], "mindlin");
    near(w[7], std::sqrt(8 * x.g_star / (2 * x.e_star)));
    near(w[8], x.mu);
    EXPECT_EQ(w[9], "rolling");
    EXPECT_EQ(w[10], "sds");
    const double delta = std::pow(3 * m * 9.81 / (4 * x.e_star * std::sqrt(x.r_star)), 2.0 / 3.0);
    near(w[11], 8 * x.g_star * std::sqrt(x.r_star * delta));  // k_r / R*^2 = S_t
    EXPECT_EQ(w[12], "0");
    near(w[13], x.mu_r);
    EXPECT_EQ(w[14], "damping");
    EXPECT_EQ(w[15], "tsuji");
  }
  EXPECT_EQ(deck.warnings.size(), 2u);  // the constant k_roll, the limit on the total F_n
}

TEST(LammpsExport, HertzMindlinEpsdRollingStiffness) {
  const study::TestConfig c =
      hertz_config({{"material.rolling_model", "epsd2"}, {"material.rolling_damping", "0.3"}});
  const std::vector<std::string> epsd2 = model_words(study::lammps_aor_deck(c).input, "pair_model");
  const study::TestConfig d = hertz_config({{"material.rolling_model", "epsd"}});
  const std::vector<std::string> epsd = model_words(study::lammps_aor_deck(d).input, "pair_model");
  ASSERT_EQ(epsd.size(), 16u);
  ASSERT_EQ(epsd2.size(), 16u);
  // epsd's k_r = 2.25 (4/3 E* a) mu_r^2 R*^2, epsd2's S_t R*^2 = 8 G* a R*^2, at the same a.
  const double nu = 0.25, ratio = 2.25 * 4.0 / 3.0 * 0.2 * 0.2 * (4 * (2 - nu) * (1 + nu)) /
                                  (8 * 2 * (1 - nu * nu));
  EXPECT_NEAR(std::stod(epsd[11]) / std::stod(epsd2[11]), ratio, 1e-8);
  // epsd2 has no rolling dashpot, so material.rolling_damping is not refused; epsd's is.
  EXPECT_THROW(study::lammps_aor_deck(hertz_config(
                   {{"material.rolling_model", "epsd"}, {"material.rolling_damping", "0.3"}})),
               study::ConfigError);
}

TEST(LammpsExport, RefusesWhatHertzMindlinCannotMapNamingTheKey) {
  auto refusal = [](const std::vector<std::pair<std::string, std::string>>& keys) {
    try {
      study::lammps_aor_deck(hertz_config(keys));
    } catch (const study::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("exported");
  };
  EXPECT_NE(
      refusal({{"material.rolling_model", "cdt"}}).find("test: material.rolling_model = \"cdt\""),
      std::string::npos);
  // Below e = 0.114 Repose's dashpot is beyond LAMMPS's tsuji fit (alpha(0) = 1.2728).
  EXPECT_NE(refusal({{"material.restitution", "0.1"}}).find("material.restitution = 0.1"),
            std::string::npos);
  EXPECT_NE(refusal({{"material.wall_restitution", "0.05"}}).find("material.wall_restitution"),
            std::string::npos);
  EXPECT_EQ(refusal({{"material.restitution", "0.12"}}), "exported");
  // JKR and the simplified JKR have no exact LAMMPS counterpart (yet).
  EXPECT_NE(refusal({{"material.cohesion_model", "jkr"}, {"material.work_of_adhesion", "0.05"}})
                .find("material.cohesion_model = \"jkr\" cannot be exported"),
            std::string::npos);
  EXPECT_NE(
      refusal({{"material.cohesion_model", "sjkr"}, {"material.cohesion_energy_density", "1e5"}})
          .find("material.cohesion_model = \"sjkr\" cannot be exported"),
      std::string::npos);
  // Disks: refused by the configuration itself (Hertz's law is that of spheres).
  EXPECT_THROW(hertz_config({{"material.mass_model", "disk"}}), study::ConfigError);
}

// A dump of `x`, `r` with the columns in another order and the atoms shuffled, after an earlier
// snapshot that must be skipped.
std::string write_dump(const std::vector<Vec>& x, const std::vector<double>& r) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("repose_test_lammps_" + std::to_string(::getpid()) + ".dump"))
                               .string();
  std::ofstream out(path);
  out.precision(17);
  out << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n-1 1\n-1 1\n"
         "-0.5 0.5\nITEM: ATOMS id x y radius\n1 0 0 1\n";
  out << "ITEM: TIMESTEP\n1234\nITEM: NUMBER OF ATOMS\n"
      << x.size() << "\nITEM: BOX BOUNDS ff ff pp\n-1 1\n-1 1\n-0.5 0.5\n"
      << "ITEM: ATOMS radius vx y id x\n";
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t i = (k * 7919) % x.size();  // a permutation (7919 is prime)
    out << r[i] << " 0 " << x[i].y() << " " << i + 1 << " " << x[i].x() << "\n";
  }
  return path;
}

TEST(LammpsDump, AHeapReadBackMeasuresAsRepose) {
  std::vector<Vec> x;
  std::vector<double> r;
  const double plate = 4e-3;
  synthetic_heap(32.0, plate, x, r);
  ASSERT_NE(x.size() % 7919, 0u);
  const std::string path = write_dump(x, r);
  const study::DumpSnapshot s = study::read_last_dump_snapshot(path);
  EXPECT_EQ(s.timestep, 1234);
  ASSERT_EQ(s.id.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(s.id[i], static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(s.position[i].x(), x[i].x());
    EXPECT_EQ(s.position[i].y(), x[i].y());
    EXPECT_EQ(s.radius[i], r[i]);
  }
  const study::MeasureSettings settings{plate, 0, 0.15, 0.85};
  const study::HeapMeasurement direct = study::measure_heap(x, r, settings);
  const study::HeapMeasurement read = study::measure_heap(s.position, s.radius, settings);
  ASSERT_TRUE(read.ok) << read.problem;
  EXPECT_EQ(read.aor_mean_deg, direct.aor_mean_deg);  // the same method on the same disks
  EXPECT_EQ(read.left.angle_deg, direct.left.angle_deg);
  EXPECT_NEAR(read.aor_mean_deg, 32.0, 0.5);  // the heap's angle
  std::filesystem::remove(path);
}

TEST(LammpsDump, RefusesADumpWithoutRadiusNamingTheLine) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("repose_test_bad_" + std::to_string(::getpid()) + ".dump"))
                               .string();
  {
    std::ofstream out(path);
    out << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y\n1 0 0\n";
  }
  try {
    study::read_last_dump_snapshot(path);
    ADD_FAILURE() << "a dump without radius was read";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":5: the ATOMS columns lack 'radius'"),
              std::string::npos)
        << e.what();
  }
  {
    std::ofstream out(path);
    out << "not a dump\n";
  }
  EXPECT_THROW(study::read_last_dump_snapshot(path), study::ConfigError);
  {
    std::ofstream out(path);
    out << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n3\nITEM: ATOMS id x y radius\n1 0 0 1\n";
  }
  EXPECT_THROW(study::read_last_dump_snapshot(path), study::ConfigError);  // 1 of 3 atoms
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace repose::test
