// Evaluation of one contact: the parts of the contact law in their fixed order.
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

namespace {

// Caps |value| at limit; returns whether it was capped (the contact slips).
bool cap_magnitude(double& value, double limit) {
  if (std::abs(value) <= limit) return false;
  value = std::copysign(limit, value);
  return true;
}

}  // namespace

ContactResult evaluate_contact(const ContactGeometry& geometry, const ContactCoefficients& k,
                               const ContactBody& body_1, const ContactBody& body_2,
                               double vdw_force_n, double dt_s, ContactHistory& history) {
  ContactResult result;
  const Vec& n = geometry.normal;
  const Vec t = perpendicular(n);
  Vec force{0, 0};

  if (geometry.overlap_m > 0) {
    result.touching = true;
    // Relative velocity of body 2's contact point with respect to body 1's.
    const Vec relative_velocity = body_2.velocity - body_1.velocity;
    const double normal_velocity = relative_velocity.dot(n);
    const double slip_velocity =
        relative_velocity.dot(t) - (body_1.omega * body_1.lever_m + body_2.omega * body_2.lever_m);

    // 1. Normal: linear spring without tension plus a viscous dashpot.
    const double normal_spring = k.kn * geometry.overlap_m;
    const double normal_dashpot = -k.normal_dashpot * normal_velocity;
    result.normal_spring_force_n = normal_spring;

    // 2. Shear: incremental spring F_s <- F_s - ks du_s plus the dashpot; Coulomb limit
    //    |F_s| <= mu F_n. A sliding contact carries exactly mu F_n (spring at the limit, no
    //    dashpot).
    double shear_spring = history.shear_force_n - k.ks * slip_velocity * dt_s;
    double shear_total = shear_spring - k.shear_dashpot * slip_velocity;
    if (cap_magnitude(shear_total, k.friction * normal_spring)) shear_spring = shear_total;
    history.shear_force_n = shear_spring;

    // 3. Rolling resistance, eqs. 9-13: M_r^k <- M_r^k - k_r dtheta_r, dtheta_r = (w1 - w2) dt,
    // plus
    //    the viscous part of eq. 14, M_r^d = -C_r (w1 - w2); the total is limited by eq. 13,
    //    |M_r| <= mu_r Rbar F_n, and a contact rolling at the limit carries exactly that.
    const double relative_omega = body_1.omega - body_2.omega;
    double rolling_spring = history.rolling_moment_n_m - k.kr * relative_omega * dt_s;
    double rolling_total = rolling_spring - k.rolling_dashpot * relative_omega;
    if (cap_magnitude(rolling_total,
                      k.rolling_resistance * geometry.effective_radius_m * normal_spring)) {
      rolling_spring = rolling_total;
    }
    history.rolling_moment_n_m = rolling_spring;

    force = (normal_spring + normal_dashpot) * n + shear_total * t;
    // Torque of the shear force at each body's contact point (branch +lever n on body 1 with force
    // -F_s t, branch -lever n on body 2 with force +F_s t): both are -lever F_s.
    result.torque_1 = -body_1.lever_m * shear_total + rolling_total;
    result.torque_2 = -body_2.lever_m * shear_total - rolling_total;

    result.elastic_energy_j = 0.5 * normal_spring * geometry.overlap_m;
    if (k.ks > 0) result.elastic_energy_j += 0.5 * shear_spring * shear_spring / k.ks;
    if (k.kr > 0) result.elastic_energy_j += 0.5 * rolling_spring * rolling_spring / k.kr;
  } else {
    // 4'. Apart: the springs are released.
    history = ContactHistory{};
  }

  // 4. van der Waals (eqs. 6-7), attractive, in contact and across small gaps.
  force -= vdw_force_n * n;
  result.force_on_2 = force;
  return result;
}

}  // namespace repose::engine
