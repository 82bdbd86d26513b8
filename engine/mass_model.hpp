// Mass and moment of inertia of a particle under the world's mass model (see MassModel).
#pragma once

#include <numbers>

#include "engine/definitions.hpp"

namespace repose::engine {

struct MassProperties {
  double mass_kg;
  double inertia_kg_m2;  // about the particle's centre, axis z
};

inline MassProperties mass_properties(MassModel model, double radius_m, double density_kg_m3,
                                      double thickness_m) {
  const double r2 = radius_m * radius_m;
  if (model == MassModel::disk) {
    const double m = density_kg_m3 * std::numbers::pi * r2 * thickness_m;  // m = rho pi R^2 t
    return {m, 0.5 * m * r2};                                              // I = m R^2 / 2
  }
  const double m = 4.0 / 3.0 * std::numbers::pi * r2 * radius_m * density_kg_m3;  // 4/3 pi R^3 rho
  return {m, 0.4 * m * r2};                                                       // I = 2/5 m R^2
}

}  // namespace repose::engine
