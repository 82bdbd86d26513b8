#include "study/export/lammps_granular.hpp"

#include <cmath>
#include <sstream>

namespace repose::study {

double mass_velocity_damping_per_s(double damping_ratio, double kn_n_per_m, double m_eff_kg) {
  return 2 * damping_ratio * std::sqrt(kn_n_per_m / m_eff_kg);
}

std::string granular_arguments(const LammpsGranular& m) {
  std::ostringstream s;
  s.precision(10);
  s << "hooke " << m.kn_n_per_m << " " << m.eta_n0_per_s << " tangential linear_history "
    << m.kt_n_per_m << " " << m.xgammat << " " << m.friction << " rolling sds " << m.k_roll_n_per_m
    << " " << m.gamma_roll << " " << m.rolling_resistance << " damping mass_velocity";
  return s.str();
}

}  // namespace repose::study
