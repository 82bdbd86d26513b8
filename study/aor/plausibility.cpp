// Plausibility warnings of a test configuration (see plausibility.hpp).
#include "study/aor/plausibility.hpp"

#include <cmath>

#include "study/aor/aor_test.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

std::string digits(double value) {
  return significant_digits_text(value, 3);
}

// The largest particles against the cylinder's width.
void check_particles_across(const TestConfig& c, std::vector<std::string>& out) {
  const double across = c.test.cylinder_diameter_m / c.psd.max_m;
  if (across >= kMinParticlesAcrossCylinder) return;
  out.push_back(c.where("psd.max") + " = " + digits(c.psd.max_m) + " m: only " + digits(across) +
                " of the largest particles fit across the cylinder (" +
                c.where("test.cylinder_diameter") + " = " + digits(c.test.cylinder_diameter_m) +
                " m); a powder test has many (the paper: 20); sizes are in metres");
}

// The lift against the speed a particle gains falling the cylinder's height, sqrt(2 g H): a
// faster lift drags the powder up instead of releasing it.
void check_lift_speed(const TestConfig& c, std::vector<std::string>& out) {
  const double free_fall_m_s = std::sqrt(2 * c.solver.gravity_m_s2 * c.test.cylinder_height_m);
  if (!(c.test.lift_speed_m_s > free_fall_m_s)) return;
  out.push_back(c.where("test.lift_speed") + " = " + digits(c.test.lift_speed_m_s) +
                " m/s is faster than free fall over the cylinder height, sqrt(2 g H) = " +
                digits(free_fall_m_s) +
                " m/s: the powder cannot follow the walls down as in a lift test (the paper "
                "lifts at 6 mm/s = 6e-3 m/s); speeds are in m/s");
}

// Cohesion against weight at the smallest size, where it is largest (eq. 8 over m g).
void check_bond_number(const TestConfig& c, std::vector<std::string>& out) {
  if (!(c.material.contact.hamaker_j > 0) || !(c.solver.gravity_m_s2 > 0)) return;
  const double bond = bond_number(c.material, c.solver.gravity_m_s2, c.psd.min_m);
  if (!(bond > kMaxPlausibleBond)) return;
  out.push_back(
      "Bond number " + digits(bond) + " at d = " + digits(c.psd.min_m * 1e6) +
      " um: van der Waals at contact is that many times the weight, so the particles "
      "stick to each other and to the walls and the heap stands as a cohesive lump "
      "rather than flowing (free flowing: below about 1; the paper's 20 um disks: about 0.1). "
      "Check " +
      c.where("material.density") + " = " + digits(c.material.density_kg_m3) + " kg/m^3, " +
      c.where("material.hamaker") + " = " + digits(c.material.contact.hamaker_j) +
      " J and material.mass_model (" + engine::to_string(c.material.mass_model) + ")");
}

// A porosity by volume below what random packings of spheres settle to (test.dimensions = 3).
void check_sphere_porosity(const TestConfig& c, std::vector<std::string>& out) {
  if (c.test.dimensions != 3 || c.test.fill != FillMethod::porosity) return;
  if (!(c.test.porosity < kLowestSettledSpherePorosity)) return;
  out.push_back(c.where("test.porosity") + " = " + digits(c.test.porosity) +
                ": in 3D a porosity by volume, and random packings of spheres settle to about "
                "0.36-0.42 (Table 5's 0.30 is 2D): the bed will settle above the fill height");
}

}  // namespace

std::vector<std::string> plausibility_warnings(const TestConfig& config) {
  std::vector<std::string> warnings;
  check_particles_across(config, warnings);
  check_lift_speed(config, warnings);
  check_bond_number(config, warnings);
  check_sphere_porosity(config, warnings);
  return warnings;
}

}  // namespace repose::study
