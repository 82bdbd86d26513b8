// Repose's contact law as LAMMPS's granular pair style (pair_style granular, LAMMPS 29 Sep 2021):
// the arguments of pair_coeff and fix wall/gran[/region] for one kind of contact, the mapping of
// bench/peers/README.md.
//
//   hooke kn eta_n0          | normal: spring kn (N/m), dashpot eta_n0 m_eff (damping
//                            |   mass_velocity; Repose's is 2 beta_n sqrt(m_eff kn) per contact)
//   tangential linear_history kt xgammat mu | shear spring kt = ks, dashpot xgammat x the normal
//                            |   one, Coulomb limit mu
//   rolling sds k_roll gamma_roll mu_roll   | k_roll = ks: torque Rbar k_roll Rbar theta =
//                            |   ks Rbar^2 theta = k_r theta (eq. 10), limit mu_r Rbar Fn (eq. 13)
#pragma once

#include <string>

namespace repose::study {

struct LammpsGranular {
  double kn_n_per_m = 0;
  double eta_n0_per_s = 0;  // mass_velocity damping: normal dashpot eta_n0 m_eff (N s/m)
  double kt_n_per_m = 0;
  double xgammat = 0;  // shear dashpot / normal dashpot
  double friction = 0;
  double k_roll_n_per_m = 0;
  double gamma_roll = 0;
  double rolling_resistance = 0;
};

// The eta_n0 of LAMMPS's mass_velocity damping that gives Repose's dashpot 2 beta sqrt(m_eff kn)
// for a contact of effective mass m_eff (kg): eta_n0 = 2 beta sqrt(kn / m_eff) (1/s).
double mass_velocity_damping_per_s(double damping_ratio, double kn_n_per_m, double m_eff_kg);

// "hooke ... damping mass_velocity", ten significant digits.
std::string granular_arguments(const LammpsGranular& model);

}  // namespace repose::study
