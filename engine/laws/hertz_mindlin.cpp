// The Hertz-Mindlin law: effective constants, per-pair coefficients, energy and the stiffest
// contact (see hertz_mindlin.hpp).
#include "engine/laws/hertz_mindlin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace repose::engine {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

double hertz_effective_modulus(double e1_pa, double nu1, double e2_pa, double nu2) {
  return 1.0 / ((1.0 - nu1 * nu1) / e1_pa + (1.0 - nu2 * nu2) / e2_pa);
}

double mindlin_effective_shear_modulus(double e1_pa, double nu1, double e2_pa, double nu2) {
  return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / e1_pa + 2.0 * (2.0 - nu2) * (1.0 + nu2) / e2_pa);
}

double restitution_damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
}

double hertz_max_overlap_m(double e_star_pa, double r_star_m, double m_star_kg, double speed_m_s) {
  return std::pow(
      15.0 * m_star_kg * speed_m_s * speed_m_s / (16.0 * e_star_pa * std::sqrt(r_star_m)), 0.4);
}

double hertz_contact_duration_s(double e_star_pa, double r_star_m, double m_star_kg,
                                double speed_m_s) {
  // 2.9432 = 2 * integral_0^1 dx / sqrt(1 - x^(5/2)).
  return 2.9432 * hertz_max_overlap_m(e_star_pa, r_star_m, m_star_kg, speed_m_s) / speed_m_s;
}

HertzMindlin::HertzMindlin(const WorldDef& def)
    : def_(def.contact),
      rolling_(def.contact.hertz_mindlin.rolling_model),
      cohesion_(def.contact.hertz_mindlin.cohesion_model),
      work_of_adhesion_(def.contact.hertz_mindlin.work_of_adhesion_j_m2),
      cohesion_density_(def.contact.hertz_mindlin.cohesion_energy_density_j_m3),
      reach_m_(def.contact.hamaker_j > 0 ? def.contact.vdw_cutoff_m : 0.0) {
  const HertzMindlinDef& h = def_.hertz_mindlin;
  const double e = h.youngs_modulus_pa, nu = h.poisson_ratio;
  const double e_wall = h.wall_youngs_modulus(), nu_wall = h.wall_poisson();
  e_star_pp_pa_ = hertz_effective_modulus(e, nu, e, nu);
  g_star_pp_pa_ = mindlin_effective_shear_modulus(e, nu, e, nu);
  e_star_pw_pa_ = hertz_effective_modulus(e, nu, e_wall, nu_wall);
  g_star_pw_pa_ = mindlin_effective_shear_modulus(e, nu, e_wall, nu_wall);
  const double tsuji = -2.0 * std::sqrt(5.0 / 6.0);
  damping_pp_ = tsuji * restitution_damping_ratio(h.restitution);
  damping_pw_ = tsuji * restitution_damping_ratio(h.wall_restitution_or_default());
  if (cohesion_ == CohesionModel::jkr) {
    // A JKR contact stretches to -delta_c before it breaks: the lists must reach the largest
    // delta_c, that of the largest particle (R* = R against a wall, R/2 against its equal) and
    // the softer contact (the smaller E*).
    double r_max = 0;
    for (const ParticleDef& p : def.particles) r_max = std::max(r_max, p.radius_m);
    reach_m_ = std::max(
        reach_m_,
        jkr_break_separation_m(r_max, std::min(e_star_pp_pa_, e_star_pw_pa_), work_of_adhesion_));
  }
}

HertzMindlin::Pair HertzMindlin::particle_pair(const Particles& p, std::size_t i,
                                               std::size_t j) const {
  const double ri = p.radius[i], rj = p.radius[j];
  Pair pc;
  pc.radius_sum_m = ri + rj;
  pc.range_sq_m2 = (pc.radius_sum_m + reach_m_) * (pc.radius_sum_m + reach_m_);
  pc.effective_radius_m = ri * rj / (ri + rj);
  pc.e_star_pa = e_star_pp_pa_;
  pc.g_star_pa = g_star_pp_pa_;
  set_adhesion(pc);
  const double m_eff = 1.0 / (p.inverse_mass[i] + p.inverse_mass[j]);
  pc.damping_factor = damping_pp_ * std::sqrt(m_eff);
  if (def_.rolling_damping_ratio > 0) {
    // eq. 16: I_r = 1 / (1/(I1 + m1 r1^2) + 1/(I2 + m2 r2^2))
    const double inertia_r = 1.0 / (1.0 / (p.inertia[i] + p.mass[i] * ri * ri) +
                                    1.0 / (p.inertia[j] + p.mass[j] * rj * rj));
    pc.rolling_damping = def_.rolling_damping_ratio * std::sqrt(inertia_r);
  }
  pc.friction = def_.friction;
  pc.rolling_resistance = def_.rolling_resistance;
  pc.vdw_n_m2 = van_der_waals_prefactor(def_, 2 * ri, 2 * rj);
  pc.vdw_touching_n = van_der_waals_force_at(def_, pc.vdw_n_m2, 0.0);
  return pc;
}

HertzMindlin::Pair HertzMindlin::wall_pair(const Particles& p, std::size_t i) const {
  const double ri = p.radius[i];
  Pair pc;
  pc.radius_sum_m = ri;
  pc.range_sq_m2 = (ri + reach_m_) * (ri + reach_m_);
  pc.effective_radius_m = ri;
  pc.e_star_pa = e_star_pw_pa_;
  pc.g_star_pa = g_star_pw_pa_;
  set_adhesion(pc);
  pc.damping_factor = damping_pw_ * std::sqrt(p.mass[i]);
  if (def_.rolling_damping_ratio > 0) {
    pc.rolling_damping = def_.rolling_damping_ratio * std::sqrt(p.inertia[i] + p.mass[i] * ri * ri);
  }
  pc.friction = def_.wall_friction;
  pc.rolling_resistance = def_.wall_rolling_resistance;
  pc.vdw_n_m2 = van_der_waals_prefactor(def_, 2 * ri, kInfinity);
  pc.vdw_touching_n = van_der_waals_force_at(def_, pc.vdw_n_m2, 0.0);
  return pc;
}

double HertzMindlin::elastic_energy(const Pair& pc, double overlap_m,
                                    const History& history) const {
  // Hertz's at the overlap: the integral of F_n = 4/3 E* sqrt(R*) delta^(3/2).
  const double r_star = pc.effective_radius_m;
  const double a = std::sqrt(r_star * std::max(overlap_m, 0.0));
  double e =
      8.0 / 15.0 * pc.e_star_pa * std::sqrt(r_star) * std::pow(std::max(overlap_m, 0.0), 2.5);
  const double s_t = 8.0 * pc.g_star_pa * a;
  e += 0.5 * s_t * history.tangential_displacement_m * history.tangential_displacement_m;
  // The rolling spring of the model (cdt has none): k_r = S_t Rbar^2, or epsd's
  // 2.25 k_n mu_r^2 Rbar^2 with k_n = 4/3 E* a.
  const double mu_r = pc.rolling_resistance;
  const double k_r = rolling_ == RollingModel::epsd
                         ? 2.25 * (4.0 / 3.0) * pc.e_star_pa * a * mu_r * mu_r * r_star * r_star
                         : s_t * r_star * r_star;
  if (rolling_ != RollingModel::cdt && k_r > 0) {
    e += 0.5 * history.rolling_moment_n_m * history.rolling_moment_n_m / k_r;
  }
  return e;
}

void HertzMindlin::set_adhesion(Pair& pc) const {
  if (cohesion_ != CohesionModel::jkr) return;
  pc.jkr_break_m = jkr_break_separation_m(pc.effective_radius_m, pc.e_star_pa, work_of_adhesion_);
  pc.jkr_pull_off_n = jkr_pull_off_force_n(pc.effective_radius_m, work_of_adhesion_);
}

double HertzMindlin::stiffest_mode_rad2_s2(double radius_m, double mass_kg, double inertia_kg_m2,
                                           bool with_walls) const {
  const double v = def_.hertz_mindlin.impact_speed_m_s;
  // Tangent stiffnesses S_n = 2 E* a, S_t = 8 G* a at the contact radius of the largest overlap
  // of an impact, a = sqrt(R* delta_max); under JKR JKR's radius at that overlap, which is larger
  // (adhesion widens the contact; at zero approach it is (2 pi w R*^2 / E*)^(1/3)).
  const auto stiffness = [&](double e_star, double g_star, double r_star, double m_star) {
    const double delta_max = hertz_max_overlap_m(e_star, r_star, m_star, v);
    const double a = cohesion_ == CohesionModel::jkr
                         ? jkr_contact_radius_m(delta_max, r_star, e_star, work_of_adhesion_)
                         : std::sqrt(r_star * delta_max);
    return std::pair{2.0 * e_star * a, 8.0 * g_star * a};
  };
  auto [s_n, s_t] = stiffness(e_star_pp_pa_, g_star_pp_pa_, 0.5 * radius_m, 0.5 * mass_kg);
  if (with_walls) {
    const auto [w_n, w_t] = stiffness(e_star_pw_pa_, g_star_pw_pa_, radius_m, mass_kg);
    s_n = std::max(s_n, w_n);
    s_t = std::max(s_t, w_t);
  }
  const double r2 = radius_m * radius_m;
  return std::max(s_n / mass_kg, s_t * (1.0 / mass_kg + r2 / inertia_kg_m2));
}

double HertzMindlin::shortest_duration_s(double radius_m, double mass_kg, bool with_walls) const {
  const double v = def_.hertz_mindlin.impact_speed_m_s;
  double t_c = hertz_contact_duration_s(e_star_pp_pa_, 0.5 * radius_m, 0.5 * mass_kg, v);
  if (with_walls) {
    t_c = std::min(t_c, hertz_contact_duration_s(e_star_pw_pa_, radius_m, mass_kg, v));
  }
  return t_c;
}

}  // namespace repose::engine
