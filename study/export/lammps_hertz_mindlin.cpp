#include "study/export/lammps_hertz_mindlin.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/laws/hertz_mindlin.hpp"
#include "study/common/config_error.hpp"

namespace repose::study {

double lammps_tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * std::pow(e, 2) - 22.348 * std::pow(e, 3) +
         27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double lammps_tsuji_restitution(double alpha) {
  if (alpha > lammps_tsuji_alpha(0.0)) {
    throw std::domain_error("alpha above the tsuji fit's largest, alpha(0)");
  }
  if (alpha <= lammps_tsuji_alpha(1.0)) return 1.0;
  double low = 0.0, high = 1.0;  // alpha(low) >= alpha > alpha(high)
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (lammps_tsuji_alpha(mid) >= alpha ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

namespace {

// Repose's Tsuji dashpot 2 sqrt(5/6) |beta| sqrt(S_n m*) written as alpha sqrt(k_n m*) with
// LAMMPS's k_n = 2/3 S_n: alpha = sqrt(5) |beta(e)|.
double repose_tsuji_alpha(double restitution) {
  return std::sqrt(5.0) * std::abs(engine::restitution_damping_ratio(restitution));
}

void refuse_restitution(const TestConfig& config, const std::string& key, double e) {
  const double alpha = repose_tsuji_alpha(e);
  if (alpha <= lammps_tsuji_alpha(0.0)) return;
  std::ostringstream s;
  s << config.where(key) << " = " << e
    << " cannot be exported to LAMMPS: its dashpot, alpha = sqrt(5) |beta(e)| = " << alpha
    << ", is beyond the largest of LAMMPS's tsuji damping (alpha(0) = 1.2728, reached at "
       "e = 0.114); give a restitution of at least 0.114";
  throw ConfigError(s.str());
}

}  // namespace

void refuse_unmappable_hertz_mindlin(const TestConfig& config) {
  const engine::HertzMindlinDef& h = config.material.contact.hertz_mindlin;
  if (h.rolling_model == engine::RollingModel::cdt) {
    throw ConfigError(config.where("material.rolling_model") +
                      " = \"cdt\" cannot be exported to LAMMPS: its granular pair style has no "
                      "constant-torque rolling model (rolling sds is a spring-dashpot-slider); "
                      "use \"rrlinear\", \"epsd\" or \"epsd2\"");
  }
  if (h.cohesion_model != engine::CohesionModel::hamaker) {
    throw ConfigError(config.where("material.cohesion_model") + " = \"" +
                      engine::to_string(h.cohesion_model) +
                      "\" cannot be exported to LAMMPS yet: LAMMPS's jkr normal model breaks "
                      "contacts at another separation than Johnson's (docs/contact_laws.md) and "
                      "its granular style has no simplified JKR; use \"hamaker\" with "
                      "material.hamaker = 0 to export");
  }
  refuse_restitution(config, "material.restitution", h.restitution);
  if (h.wall_restitution)
    refuse_restitution(config, "material.wall_restitution", *h.wall_restitution);
}

LammpsHertzMindlin lammps_hertz_mindlin(const TestConfig& config, double r_mean_m, double m_mean_kg,
                                        bool wall) {
  const engine::ContactModelDef& c = config.material.contact;
  const engine::HertzMindlinDef& h = c.hertz_mindlin;
  const double e_p = h.youngs_modulus_pa, nu_p = h.poisson_ratio;
  const double e_2 = wall ? h.wall_youngs_modulus() : e_p, nu_2 = wall ? h.wall_poisson() : nu_p;
  const double e_star = engine::hertz_effective_modulus(e_p, nu_p, e_2, nu_2);
  const double g_star = engine::mindlin_effective_shear_modulus(e_p, nu_p, e_2, nu_2);
  const double r_star = wall ? r_mean_m : 0.5 * r_mean_m;

  LammpsHertzMindlin m;
  m.restitution = wall ? h.wall_restitution_or_default() : h.restitution;
  m.tsuji_restitution = lammps_tsuji_restitution(repose_tsuji_alpha(m.restitution));
  if (wall) {  // fix wall/gran: E* = E / (2 (1 - nu)); nu = 0 makes it E / 2
    m.youngs_modulus_pa = 2 * e_star;
    m.poisson_ratio = 0;
    m.kt_pa = 8 * g_star;
  } else {  // pair_coeff: E* = E / (2 (1 - nu^2)), k_t NULL = 8 G* (1/G* = 4 (2 - nu)(1 + nu)/E)
    m.youngs_modulus_pa = e_p;
    m.poisson_ratio = nu_p;
  }
  m.xgammat = std::sqrt(4 * g_star / e_star);  // c_t / c_n = sqrt(S_t / S_n)
  m.friction = wall ? c.wall_friction : c.friction;
  m.rolling_resistance = wall ? c.wall_rolling_resistance : c.rolling_resistance;
  // Hertz at rest under the weight m g: m g = 4/3 E* sqrt(R*) delta^(3/2).
  m.reference_overlap_m = std::pow(
      3 * m_mean_kg * config.solver.gravity_m_s2 / (4 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
  const double root = std::sqrt(r_star * m.reference_overlap_m);  // contact radius a (m)
  // k_roll = k_r / R*^2: rrlinear and epsd2 k_r = S_t R*^2, S_t = 8 G* a; epsd
  // k_r = 2.25 k_n mu_r^2 R*^2 with k_n = F_n / delta = 4/3 E* a.
  m.k_roll_n_per_m = h.rolling_model == engine::RollingModel::epsd
                         ? 2.25 * (4.0 / 3.0) * e_star * root * std::pow(m.rolling_resistance, 2)
                         : 8 * g_star * root;
  return m;
}

std::string hertz_mindlin_arguments(const LammpsHertzMindlin& m) {
  std::ostringstream s;
  s.precision(10);
  s << "hertz/material " << m.youngs_modulus_pa << " " << m.tsuji_restitution << " "
    << m.poisson_ratio << " tangential mindlin ";
  if (m.kt_pa > 0) {
    s << m.kt_pa;
  } else {
    s << "NULL";
  }
  s << " " << m.xgammat << " " << m.friction << " rolling sds " << m.k_roll_n_per_m << " 0 "
    << m.rolling_resistance << " damping tsuji";
  return s.str();
}

std::string hertz_mindlin_legend(const LammpsHertzMindlin& pair, const LammpsHertzMindlin& wall) {
  std::ostringstream s;
  s.precision(10);
  s << "# hertz/material E e_L nu | mindlin k_t (NULL: 8 G*) xgammat (= sqrt(4 G*/E*)) mu | sds "
       "k_roll 0 mu_r | damping tsuji\n"
    << "# e_L: LAMMPS's tsuji alpha(e_L) = sqrt(5) |beta(e)|, Repose's dashpot for e = "
    << pair.restitution << " (walls: e_L " << wall.tsuji_restitution
    << " for e = " << wall.restitution
    << "); alpha(e) itself is 1/sqrt(2) of it in LAMMPS 29 Sep 2021\n"
    << "# walls: nu = 0, E = 2 E*_pw and k_t = 8 G*_pw, Repose's particle-wall moduli (fix "
       "wall/gran takes one material, E* = E / (2 (1 - nu)))\n";
  return s.str();
}

std::vector<std::string> hertz_mindlin_approximations(const TestConfig& config,
                                                      const LammpsHertzMindlin& pair,
                                                      const LammpsHertzMindlin& wall) {
  std::vector<std::string> w;
  std::ostringstream s;
  s << "material.rolling_model = \""
    << engine::to_string(config.material.contact.hertz_mindlin.rolling_model)
    << "\": Repose's rolling stiffness grows with the overlap as sqrt(delta); LAMMPS's rolling "
       "sds k_roll is constant, set at the overlap of a sphere of the mean radius resting under "
       "its own weight ("
    << pair.reference_overlap_m << " m: k_roll " << pair.k_roll_n_per_m << " N/m; walls "
    << wall.reference_overlap_m << " m: " << wall.k_roll_n_per_m
    << " N/m), so a contact at overlap delta rolls sqrt(delta / delta_ref) times more softly "
       "than in Repose before reaching the same limit";
  w.push_back(s.str());
  w.push_back(
      "material.friction: LAMMPS caps the tangential force and the rolling pseudo-force at mu "
      "|F_n| with F_n including the normal dashpot; Repose caps them at mu times the elastic "
      "force F_n");
  return w;
}

}  // namespace repose::study
