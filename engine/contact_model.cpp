// PFC deformability: the normal stiffness from the effective modulus.
#include "engine/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace repose::engine {

double normal_stiffness_from_modulus(const ContactModelDef& def, MassModel mass_model,
                                     double thickness_m, double radius_1_m, double radius_2_m) {
  const double r = std::min(radius_1_m, radius_2_m);
  const double area = mass_model == MassModel::disk ? 2.0 * r * thickness_m      // A = 2 r t (2D)
                                                    : std::numbers::pi * r * r;  // A = pi r^2
  const double length = std::isinf(radius_2_m) ? radius_1_m : radius_1_m + radius_2_m;
  return area * def.effective_modulus_pa / length;  // kn = A E* / L
}

}  // namespace repose::engine
