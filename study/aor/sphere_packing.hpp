// The fill of the AOR test in space (test.dimensions = 3): spheres placed without overlaps in the
// lifted tube by random sequential addition, the loose "insertion" a LIGGGHTS or EDEM user makes
// (LIGGGHTS's fix insert/pack), which the settle then packs under gravity.
//
// Random sequential addition cannot place spheres beyond a packing fraction of about 0.38 (its
// jamming limit for equal spheres), while a settled bed of spheres holds about 0.6. The spheres of
// a fill of porosity n (a volume (1 - n) pi (D/2)^2 h) are therefore placed over a taller region,
// h (1 - n) / kInsertionFraction high, and fall to about h as they settle: the porosity sets the
// amount of powder, as in 2D, and the settled porosity is measured and reported.
#pragma once

#include <functional>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct DepositedSphere {
  engine::Vec3 position;  // m, z up
  double radius_m;
};

// The packing fraction the insertion region is sized for (random sequential addition reaches it
// within a few tens of tries per sphere).
inline constexpr double kInsertionFraction = 0.30;

// Radii drawn from next_radius() until their volume, sum 4/3 pi r^3, reaches volume_m3 (the last
// one takes it over).
std::vector<double> radii_for_volume(double volume_m3, const std::function<double()>& next_radius);

// Places every sphere, largest first, at a uniformly random position inside the tube of radius
// tube_radius_m about the z axis, between the floor z = 0 and top_m, touching neither the tube,
// the floor, the top nor another sphere (tries per sphere: kInsertionTries). Returns the spheres
// in the order placed, or an empty vector when one of them found no place.
inline constexpr int kInsertionTries = 2000;
std::vector<DepositedSphere> random_sequential_fill(std::vector<double> radii, double tube_radius_m,
                                                    double top_m,
                                                    const std::function<double()>& uniform01);

// The volume (m^3) of a sphere of radius r centred at height z below the plane at height top:
// none, a cap pi c^2 (3 r - c) / 3 of height c = top - (z - r), or all of it.
double sphere_volume_below(double z_m, double radius_m, double top_m);

// The porosity of the spheres in the tube of radius tube_radius_m from the floor z = 0 up to
// top_m: 1 - (their volume below top_m) / (pi R^2 top_m). The spheres lie inside the tube.
double porosity_in_tube(const std::vector<engine::Vec3>& position,
                        const std::vector<double>& radius, double tube_radius_m, double top_m);

}  // namespace repose::study
