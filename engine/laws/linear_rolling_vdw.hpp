// The first contact law (contact_law.hpp): PFC "linear" + "rrlinear" + Hamaker van der Waals, for
// disks in 2D. Its definition is ContactModelDef (definitions.hpp).
//
// One contact is evaluated in a fixed order (as MercuryDPM's Interaction::computeForce does):
// geometry (from the branch vector the world passes), then the normal part, then friction and
// rolling, which read the normal spring force (touching_contact), then van der Waals
// (van_der_waals_force), which acts across small gaps as well as in contact. Each part is a few
// lines with the paper's equation next to it.
//
// Conventions. A contact joins body 1 and body 2 (for a particle-wall contact body 1 is the wall);
// n is the unit normal from body 1 to body 2 and t = perpendicular(n). The force returned acts on
// body 2; body 1 receives its opposite. Choices where codes differ, stated once here:
//  - the normal spring has no tension (F = kn delta, delta > 0) and the normal dashpot acts in full
//    while the bodies overlap (PFC linear, dashpot mode 0), so the restitution coefficient is
//    exactly exp(-pi beta / sqrt(1 - beta^2));
//  - the Coulomb limit and the rolling-torque limit (eq. 13) use the linear spring's normal force,
//    as PFC does; the van der Waals force is added after the spring law, as the paper's Fish
//    function did, so it enters the limits only through the overlap it causes;
//  - the limits apply to the total shear force and rolling moment (spring plus dashpot, as LAMMPS
//    does): a sliding contact carries exactly mu F_n, its spring set to that and its dashpot off,
//    and likewise a contact rolling at the limit carries exactly mu_r Rbar F_n.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/contact_law.hpp"
#include "engine/definitions.hpp"
#include "engine/laws/contact_parts.hpp"
#include "engine/laws/linear_lanes.hpp"
#include "engine/space.hpp"
#include "engine/vector_path.hpp"

namespace repose::engine {

// What a contact of this law remembers from step to step; kept across neighbour-list rebuilds.
struct LinearRollingVdwHistory {
  double shear_force_n = 0;       // incremental shear spring force along t (on body 2)
  double rolling_moment_n_m = 0;  // rolling spring moment M_r^k (on body 1; body 2 gets -M)

  // The order of the checkpoint bytes (world_state.cpp).
  static constexpr std::array<double LinearRollingVdwHistory::*, 2> kFields{
      &LinearRollingVdwHistory::shear_force_n, &LinearRollingVdwHistory::rolling_moment_n_m};

  // The same contact seen with its bodies numbered the other way round (n -> -n, t -> -t): the
  // shear force on body 2 along t keeps its value (-F_s t = F_s (-t)), the rolling moment on body
  // 1 changes sign (it was -M on the new body 1).
  LinearRollingVdwHistory swapped_bodies() const { return {shear_force_n, -rolling_moment_n_m}; }
};

// Per-contact coefficients, from the radii and masses of the two bodies.
struct ContactCoefficients {
  double kn = 0;                  // N/m
  double ks = 0;                  // N/m
  double kr = 0;                  // N m/rad, eq. 10: k_r = ks Rbar^2
  double normal_dashpot = 0;      // N s/m, 2 beta_n sqrt(m_eff kn)
  double shear_dashpot = 0;       // N s/m, 2 beta_s sqrt(m_eff ks)
  double rolling_dashpot = 0;     // N m s/rad, eqs. 14-15: eta_r sqrt(I_r k_r)
  double friction = 0;            // mu
  double rolling_resistance = 0;  // mu_r
};

// eq. 10: k_r = ks Rbar^2 (N m/rad), from the shear stiffness (N/m) and Rbar (m).
inline double rolling_stiffness(double ks, double rbar_m) {
  return ks * rbar_m * rbar_m;
}

// What a pair's radii (m) give it: the radius sum R1 + R2, the range (R1 + R2 + reach)^2 within
// which it interacts, and Rbar = R1 R2 / (R1 + R2) (eq. 11). A wall is body 1 with R1 = 0: its
// sum is R (0 + R is R for R > 0) and its Rbar R.
struct PairExtent {
  double radius_sum_m, range_sq_m2, effective_radius_m;
};
inline PairExtent pair_extent(double radius_1_m, double radius_2_m, double reach_m) {
  PairExtent x;
  x.radius_sum_m = radius_1_m + radius_2_m;
  x.range_sq_m2 = (x.radius_sum_m + reach_m) * (x.radius_sum_m + reach_m);
  x.effective_radius_m = radius_1_m == 0 ? radius_2_m : radius_1_m * radius_2_m / x.radius_sum_m;
  return x;
}

// Coefficients of a touching contact from its springs (N/m), effective mass m_eff (kg), effective
// radius Rbar (m) and the rolling inertia I_r of eq. 16 (kg m^2).
inline ContactCoefficients touching_coefficients(const ContactModelDef& def, double kn, double ks,
                                                 double m_eff, double rbar, double inertia_r,
                                                 double friction, double rolling_resistance) {
  ContactCoefficients k;
  k.kn = kn;
  k.ks = ks;
  k.kr = rolling_stiffness(ks, rbar);
  k.normal_dashpot = 2.0 * def.normal_damping_ratio * std::sqrt(m_eff * kn);
  k.shear_dashpot =
      def.shear_damping_ratio > 0 ? 2.0 * def.shear_damping_ratio * std::sqrt(m_eff * ks) : 0.0;
  // eqs. 14-15: C_r = eta_r C_crit, C_crit = sqrt(I_r k_r)
  k.rolling_dashpot =
      def.rolling_damping_ratio > 0 ? def.rolling_damping_ratio * std::sqrt(inertia_r * k.kr) : 0.0;
  k.friction = friction;
  k.rolling_resistance = rolling_resistance;
  return k;
}

// PFC deformability: kn = A E* / L with A = 2 r t in 2D (r = min(R1, R2)), or pi r^2 for the sphere
// mass model; L = R1 + R2 for two particles, L = R for a particle and a wall (pass r2 = infinity).
double normal_stiffness_from_modulus(const ContactModelDef& def, MassModel mass_model,
                                     double thickness_m, double radius_1_m, double radius_2_m);

// Stiffnesses of a contact (N/m) for particle radii r1, r2 (r2 = infinity for a wall): from the
// modulus (above) or as given.
struct SpringStiffness {
  double kn;
  double ks;
};
SpringStiffness spring_stiffness(const ContactModelDef& contact, MassModel mass_model,
                                 double thickness_m, double radius_1_m, double radius_2_m);

// The contact law of a touching contact (overlap delta > 0) over one time step dt (s): normal,
// shear and rolling parts in that order, updating the history. n is the unit normal from body 1 to
// body 2, rbar the effective radius (eq. 11). Inline: it is the engine's innermost loop. The van
// der Waals attraction is added by the caller (for touching and nearly touching pairs alike), and
// a pair that stops touching has its history reset by the caller.
inline ContactForce touching_contact(const Vec& n, double overlap_m, double rbar,
                                     const ContactCoefficients& k, const ContactBody& body_1,
                                     const ContactBody& body_2, double dt_s,
                                     LinearRollingVdwHistory& history) {
  const Vec t = perpendicular(n);
  // Relative velocity of body 2's contact point with respect to body 1's.
  const Vec relative_velocity = body_2.velocity - body_1.velocity;
  const double normal_velocity = relative_velocity.dot(n);
  const double slip_velocity =
      relative_velocity.dot(t) - (body_1.omega * body_1.lever_m + body_2.omega * body_2.lever_m);

  // 1. Normal: linear spring without tension plus a viscous dashpot.
  const double normal_spring = k.kn * overlap_m;
  const double normal_dashpot = -k.normal_dashpot * normal_velocity;

  // 2. Shear: incremental spring F_s <- F_s - ks du_s plus the dashpot; Coulomb limit
  //    |F_s| <= mu F_n. A sliding contact carries exactly mu F_n (spring at the limit, no dashpot).
  double shear_spring = history.shear_force_n - k.ks * slip_velocity * dt_s;
  double shear_total = shear_spring - k.shear_dashpot * slip_velocity;
  const bool sliding = detail::cap_magnitude(shear_total, k.friction * normal_spring);
  shear_spring = sliding ? shear_total : shear_spring;
  history.shear_force_n = shear_spring;

  // 3. Rolling resistance, eqs. 9-13: M_r^k <- M_r^k - k_r dtheta_r, dtheta_r = (w1 - w2) dt, plus
  //    the viscous part of eq. 14, M_r^d = -C_r (w1 - w2); the total is limited by eq. 13,
  //    |M_r| <= mu_r Rbar F_n, and a contact rolling at the limit carries exactly that.
  const double relative_omega = body_1.omega - body_2.omega;
  double rolling_spring = history.rolling_moment_n_m - k.kr * relative_omega * dt_s;
  double rolling_total = rolling_spring - k.rolling_dashpot * relative_omega;
  const bool rolling =
      detail::cap_magnitude(rolling_total, k.rolling_resistance * rbar * normal_spring);
  rolling_spring = rolling ? rolling_total : rolling_spring;
  history.rolling_moment_n_m = rolling_spring;

  ContactForce out;
  out.force_on_2 = (normal_spring + normal_dashpot) * n + shear_total * t;
  // Torque of the shear force at each body's contact point (branch +lever n on body 1 with force
  // -F_s t, branch -lever n on body 2 with force +F_s t): both are -lever F_s.
  out.torque_1 = -body_1.lever_m * shear_total + rolling_total;
  out.torque_2 = -body_2.lever_m * shear_total - rolling_total;
  return out;
}

// Energy (J) stored in a touching contact's normal, shear and rolling springs.
inline double contact_elastic_energy(double overlap_m, const ContactCoefficients& k,
                                     const LinearRollingVdwHistory& history) {
  double e = 0.5 * (k.kn * overlap_m) * overlap_m;
  if (k.ks > 0) e += 0.5 * history.shear_force_n * history.shear_force_n / k.ks;
  if (k.kr > 0) e += 0.5 * history.rolling_moment_n_m * history.rolling_moment_n_m / k.kr;
  return e;
}

// Per listed pair: the contact coefficients and constants of the pair (from radii and masses),
// refreshed at each rebuild so that the time step computes none of them.
struct LinearRollingVdwPair {
  ContactCoefficients k;          // valid when touching
  double radius_1_m = 0;          // R1, body 1's (0 for a wall)
  double radius_2_m = 0;          // R2, body 2's
  double radius_sum_m = 0;        // R1 + R2 (R for a wall): always radius_1_m + radius_2_m
  double reach_m = 0;             // the van der Waals cutoff where the law attracts, else 0
  double range_sq_m2 = 0;         // (R1 + R2 + reach)^2: the pair interacts when closer
  double effective_radius_m = 0;  // Rbar, eq. 11 (R for a wall)
  double vdw_n_m2 = 0;            // Q d1 d2 / (12 (d1 + d2)) (eq. 6), Q d / 12 for a wall (eq. 7)
  double vdw_touching_n = 0;      // N: the same at Z = Z0, the force of every touching contact
};

// The pairs of a whole list (particle pairs, or particle-wall contacts), field by field
// (structure of arrays, indexed by list entry), so that the batched force pass (linear_lanes.hpp)
// loads consecutive entries with plain vector loads; the same numbers as an array of
// LinearRollingVdwPair. Stored are only the fields that a few operations cannot give: the radius
// sum, the range, Rbar and k_r are computed, by operator[] as by the loops, with the operations of
// particle_pair and wall_pair (pair_extent, rolling_stiffness; lanes::LinearPairFields); friction,
// rolling resistance and reach are the law's, one value for the whole list (set() throws
// std::logic_error for a pair that differs).
class LinearPairTable {
 public:
  std::size_t size() const { return kn_.size(); }
  void resize(std::size_t n);
  void set(std::size_t e, const LinearRollingVdwPair& pair);
  // Inline: the scalar force pass asks for every entry each step, and uses Rbar and k_r only where
  // the pair touches.
  LinearRollingVdwPair operator[](std::size_t e) const {
    LinearRollingVdwPair pair;
    const PairExtent x = pair_extent(radius_1_[e], radius_2_[e], reach_m_);
    pair.k.kn = kn_[e];
    pair.k.ks = ks_[e];
    pair.k.kr = rolling_stiffness(ks_[e], x.effective_radius_m);
    pair.k.normal_dashpot = normal_dashpot_[e];
    pair.k.shear_dashpot = shear_dashpot_[e];
    pair.k.rolling_dashpot = rolling_dashpot_[e];
    pair.k.friction = friction_;
    pair.k.rolling_resistance = rolling_resistance_;
    pair.radius_1_m = radius_1_[e];
    pair.radius_2_m = radius_2_[e];
    pair.radius_sum_m = x.radius_sum_m;
    pair.reach_m = reach_m_;
    pair.range_sq_m2 = x.range_sq_m2;
    pair.effective_radius_m = x.effective_radius_m;
    pair.vdw_n_m2 = vdw_[e];
    pair.vdw_touching_n = vdw_touching_[e];
    return pair;
  }
  lanes::LinearPairFields fields() const;

 private:
  std::vector<double> kn_, ks_, normal_dashpot_, shear_dashpot_, rolling_dashpot_, radius_1_,
      radius_2_, vdw_, vdw_touching_;
  bool shared_set_ = false;  // whether a pair has given the shared fields since resize()
  double friction_ = 0, rolling_resistance_ = 0, reach_m_ = 0;
};

// The law itself, as the world calls it (the members are described in contact_law.hpp).
class LinearRollingVdw {
 public:
  using Definition = ContactModelDef;
  using Space = Plane;
  using History = LinearRollingVdwHistory;
  static constexpr ContactLawKind kKind = ContactLawKind::linear;

  using Pair = LinearRollingVdwPair;
  using PairTable = LinearPairTable;

  explicit LinearRollingVdw(const WorldDef& def)
      : LinearRollingVdw(def.contact, def.mass_model.value_or(MassModel::disk), def.thickness_m) {}
  // The law of these contacts between particles of this mass model (the 3D form of the law,
  // linear_rolling_vdw3.hpp, takes its coefficients from the sphere mass model's).
  LinearRollingVdw(const ContactModelDef& contact, MassModel mass_model, double thickness_m)
      : def_(contact),
        mass_model_(mass_model),
        thickness_m_(thickness_m),
        reach_m_(contact.hamaker_j > 0 ? contact.vdw_cutoff_m : 0.0) {}

  const ContactModelDef& definition() const { return def_; }
  // The van der Waals cutoff: the attraction acts across gaps up to it (0 without attraction).
  double reach_m() const { return reach_m_; }

  // From the particles' radii, masses and inertias (the same arrays in the plane and in space:
  // P is Particles or Particles3).
  template <class P>
  Pair particle_pair(const P& p, std::size_t i, std::size_t j) const;
  template <class P>
  Pair wall_pair(const P& p, std::size_t i) const;

  bool touches(double overlap_m) const { return overlap_m > 0; }

  // Particle i (body 1) and particle j (body 2), branch = x_j - x_i. Inline: it is the engine's
  // innermost loop. The bodies' motion is read only for a touching pair.
  bool particle_contact(const Pair& pc, const Vec& branch_m, const Particles& p, std::size_t i,
                        std::size_t j, double dt_s, History& history, ContactForce& out) const {
    const double dist_sq = branch_m.squaredNorm();
    if (!(dist_sq < pc.range_sq_m2)) {
      history = History{};  // out of range: the springs are released
      return false;
    }
    const double dist = std::sqrt(dist_sq);
    const Vec n = dist > 0 ? Vec(branch_m / dist) : Vec(1, 0);
    const double overlap = pc.radius_sum_m - dist;
    if (touches(overlap)) {
      // The contact point lies midway through the overlap.
      const ContactBody b1{p.velocity[i], p.angular_velocity[i], p.radius[i] - 0.5 * overlap};
      const ContactBody b2{p.velocity[j], p.angular_velocity[j], p.radius[j] - 0.5 * overlap};
      out = touching_contact(n, overlap, pc.effective_radius_m, pc.k, b1, b2, dt_s, history);
      // Touching, the gap is below Z0: eq. 6 at Z = Z0, computed at the rebuild.
      if (pc.vdw_n_m2 > 0) out.force_on_2 -= pc.vdw_touching_n * n;
    } else {
      history = History{};  // apart: the springs are released
      out = ContactForce{};
      if (pc.vdw_n_m2 > 0)
        out.force_on_2 -= van_der_waals_force_at(def_, pc.vdw_n_m2, -overlap) * n;
    }
    return true;
  }

  // The wall (body 1: infinite mass, no spin) and particle i (body 2), branch = x_i - the wall's
  // closest point. The range test reads "not at or beyond range", so that a particle whose
  // position is not a number still meets the wall (and the blow-up shows in the wall's force).
  bool wall_contact(const Pair& pc, const Vec& branch_m, const Wall& wall, const Particles& p,
                    std::size_t i, double dt_s, History& history, ContactForce& out) const {
    const double dist_sq = branch_m.squaredNorm();
    if (dist_sq >= pc.range_sq_m2) {
      history = History{};
      return false;
    }
    const double dist = std::sqrt(dist_sq);
    const Vec n = dist > 0 ? Vec(branch_m / dist) : wall.unit_normal();
    const double overlap = pc.radius_sum_m - dist;
    out = ContactForce{};
    if (touches(overlap)) {
      const ContactBody b1{wall.velocity, 0.0, 0.0};
      // The contact point is on the wall.
      const ContactBody b2{p.velocity[i], p.angular_velocity[i], dist};
      out = touching_contact(n, overlap, pc.effective_radius_m, pc.k, b1, b2, dt_s, history);
    } else {
      history = History{};
    }
    out.force_on_2 -= van_der_waals_force_at(def_, pc.vdw_n_m2, -overlap) * n;
    return true;
  }

  // The particle pairs of list entries first .. first + lanes.count at once, as particle_contact
  // gives them one by one (the same bits; linear_lanes.hpp): lane k joins body_1[k] and
  // partner[k], and a lane whose partner is at or beyond partner_limit is left alone (its history
  // kept, its outputs meaningless). path: sse2, avx2 or avx512, which the CPU must have.
  void particle_contacts(const LinearPairTable& pairs, std::uint32_t first, const Particles& p,
                         double dt_s, History* history, VectorPath path, ContactLanes& lanes) const;

  // The particle-wall contacts of wall list entries first .. first + lanes.count at once, as
  // wall_contact gives them one by one with the wall's closest point (the same bits): lane k joins
  // particle body_1[k] and wall partner[k] (partner_limit is not read). wall_geometry: the walls
  // as write_wall_geometry lays them out.
  void wall_contacts(const LinearPairTable& walls, std::uint32_t first, const Particles& p,
                     const double* wall_geometry, double dt_s, History* history, VectorPath path,
                     ContactLanes& lanes) const;
  // The walls for wall_contacts: lanes::kWallFields doubles per wall (linear_lanes.hpp).
  static void write_wall_geometry(const std::vector<Wall>& walls, std::vector<double>& out);

  double elastic_energy(const Pair& pc, double overlap_m, const History& history) const {
    return contact_elastic_energy(overlap_m, pc.k, history);
  }

  // The stiffest contact a particle can have: with an equal particle (kn(R, R) is the largest kn
  // over partner sizes) or, if there are walls, with a wall; the larger of its normal mode kn/m
  // and the shear mode that couples translation and spin, ks (1/m + R^2/I). The rolling spring
  // (k_r = ks Rbar^2 on I) is never stiffer than the latter.
  double stiffest_mode_rad2_s2(double radius_m, double mass_kg, double inertia_kg_m2,
                               bool with_walls) const;
  // Half the period of the damped normal oscillator, t_c = pi / (omega_n sqrt(1 - beta_n^2)),
  // omega_n = sqrt(kn / m_eff): against an equal particle (m_eff = m / 2) and, if there are
  // walls, against a wall (m_eff = m); the shorter.
  double shortest_duration_s(double radius_m, double mass_kg, bool with_walls) const;

 private:
  ContactModelDef def_;
  MassModel mass_model_;
  double thickness_m_;
  double reach_m_;
};

static_assert(ContactLaw<LinearRollingVdw>);

}  // namespace repose::engine
