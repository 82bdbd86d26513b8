// Repose's Hertz-Mindlin law (engine/laws/hertz_mindlin.hpp, docs/contact_laws.md) as LAMMPS's
// granular pair style (LAMMPS 29 Sep 2021): the arguments of pair_coeff and fix wall/gran/region
// for one kind of contact.
//
//   hertz/material E e_L nu   | F_n = 4/3 E* sqrt(R*) delta^(3/2), E* = 1/((1-nu^2)/E * 2) for a
//                             |   pair of one material: Repose's normal spring
//   damping tsuji             | eta_n = alpha(e_L) sqrt(m* k_n), k_n = 4/3 E* a = 2/3 S_n,
//                             |   alpha(e) = 1.2728 - 4.2783 e + ... + 4.8218 e^6 (LAMMPS's fit).
//                             |   Repose's dashpot 2 sqrt(5/6) |beta| sqrt(S_n m*) is
//                             |   sqrt(5) |beta(e)| sqrt(k_n m*), so the deck gives the e_L with
//                             |   alpha(e_L) = sqrt(5) |beta(e)|: the same dashpot at every
//                             overlap. |   (LAMMPS's alpha(e) is 1/sqrt(2) of sqrt(5) |beta(e)| at
//                             every e, |   so e itself would damp 0.71 times as much; later LAMMPS
//                             versions |   multiply alpha by sqrt(2), docs of 2 Sep 2026.)
//   tangential mindlin kt xgammat mu | F_t = k_t a xi, k_t = 8 G* (NULL: LAMMPS's 8 G* of E, nu),
//                             |   dashpot xgammat eta_n = sqrt(S_t / S_n) c_n = c_t, so
//                             |   xgammat = sqrt(4 G* / E*); Coulomb limit mu
//   rolling sds k_roll 0 mu_r | torque R* k_roll R* theta with a constant k_roll (N/m): Repose's
//                             |   k_r / R*^2 at a reference overlap (LammpsHertzMindlin::
//                             |   reference_overlap_m), limit mu_r R* F_n
//
// fix wall/gran (29 Sep 2021) takes one material and computes E* = E / (2 (1 - nu)) (not
// 1 - nu^2), and its NULL k_t from that material; so a wall gets nu = 0, E = 2 E*_pw and an
// explicit k_t = 8 G*_pw: Repose's particle-wall E* and G* of the two materials, exactly.
#pragma once

#include <string>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::study {

struct LammpsHertzMindlin {
  double youngs_modulus_pa = 0;    // E given to hertz/material
  double tsuji_restitution = 0;    // e_L given to damping tsuji
  double poisson_ratio = 0;        // nu given to hertz/material
  double kt_pa = 0;                // mindlin k_t = 8 G* (Pa); 0: NULL
  double xgammat = 0;              // tangential dashpot / normal dashpot
  double friction = 0;             // mu
  double k_roll_n_per_m = 0;       // sds k_roll
  double rolling_resistance = 0;   // mu_r
  double reference_overlap_m = 0;  // where k_roll equals Repose's k_r / R*^2
  double restitution = 0;          // Repose's e, for the deck's comments
};

// LAMMPS's tsuji fit alpha(e) (doc/src/pair_granular.rst), and its inverse on [0, 1] (alpha
// decreases from 1.2728 at e = 0 to 3e-4 at e = 1): the e_L whose alpha is `alpha`, 1 below
// alpha(1). Throws std::domain_error above alpha(0).
double lammps_tsuji_alpha(double restitution);
double lammps_tsuji_restitution(double alpha);

// ConfigError naming the key for what of a hertz_mindlin configuration LAMMPS cannot run: the cdt
// rolling model, a restitution below the reach of the tsuji fit (about 0.114).
void refuse_unmappable_hertz_mindlin(const TestConfig& config);

// The particle-particle (wall = false) or particle-wall model, its rolling spring at the overlap
// of a sphere of the mean radius r_mean and mean mass m_mean resting under its own weight on an
// equal sphere (on a wall).
LammpsHertzMindlin lammps_hertz_mindlin(const TestConfig& config, double r_mean_m, double m_mean_kg,
                                        bool wall);

// "hertz/material ... damping tsuji", ten significant digits.
std::string hertz_mindlin_arguments(const LammpsHertzMindlin& model);

// The deck's comment lines on these arguments (each ends with a newline).
std::string hertz_mindlin_legend(const LammpsHertzMindlin& pair, const LammpsHertzMindlin& wall);

// What the LAMMPS run does differently from Repose's, in words.
std::vector<std::string> hertz_mindlin_approximations(const TestConfig& config,
                                                      const LammpsHertzMindlin& pair,
                                                      const LammpsHertzMindlin& wall);

}  // namespace repose::study
