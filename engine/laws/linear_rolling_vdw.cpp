// The linear rolling van der Waals law: stiffness from the modulus, the per-pair coefficients and
// the stiffest contact (see linear_rolling_vdw.hpp).
#include "engine/laws/linear_rolling_vdw.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace repose::engine {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

double normal_stiffness_from_modulus(const ContactModelDef& def, MassModel mass_model,
                                     double thickness_m, double radius_1_m, double radius_2_m) {
  const double r = std::min(radius_1_m, radius_2_m);
  const double area = mass_model == MassModel::disk ? 2.0 * r * thickness_m      // A = 2 r t (2D)
                                                    : std::numbers::pi * r * r;  // A = pi r^2
  const double length = std::isinf(radius_2_m) ? radius_1_m : radius_1_m + radius_2_m;
  return area * def.effective_modulus_pa / length;  // kn = A E* / L
}

SpringStiffness spring_stiffness(const ContactModelDef& c, MassModel mass_model, double thickness_m,
                                 double radius_1_m, double radius_2_m) {
  if (c.stiffness_input == StiffnessInput::direct) {
    return {c.normal_stiffness_n_per_m, c.shear_stiffness_n_per_m};
  }
  const double kn =
      normal_stiffness_from_modulus(c, mass_model, thickness_m, radius_1_m, radius_2_m);
  return {kn, kn / c.stiffness_ratio};
}

template <class P>
LinearRollingVdw::Pair LinearRollingVdw::particle_pair(const P& p, std::size_t i,
                                                       std::size_t j) const {
  const ContactModelDef& c = def_;
  const double ri = p.radius[i];
  const double rj = p.radius[j];
  Pair pc;
  pc.radius_1_m = ri;
  pc.radius_2_m = rj;
  const PairExtent x = pair_extent(ri, rj, reach_m_);
  pc.radius_sum_m = x.radius_sum_m;
  pc.reach_m = reach_m_;
  pc.range_sq_m2 = x.range_sq_m2;
  pc.effective_radius_m = x.effective_radius_m;  // eq. 11
  const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, rj);
  const double m_eff = 1.0 / (p.inverse_mass[i] + p.inverse_mass[j]);
  // eq. 16: I_r = 1 / (1/(I1 + m1 r1^2) + 1/(I2 + m2 r2^2)), needed by the rolling dashpot
  const double inertia_r = c.rolling_damping_ratio > 0
                               ? 1.0 / (1.0 / (p.inertia[i] + p.mass[i] * ri * ri) +
                                        1.0 / (p.inertia[j] + p.mass[j] * rj * rj))
                               : 0.0;
  pc.k = touching_coefficients(c, s.kn, s.ks, m_eff, pc.effective_radius_m, inertia_r, c.friction,
                               c.rolling_resistance);
  // eq. 6 at unit gap: F = Q / (12 Z^2) d1 d2 / (d1 + d2)
  pc.vdw_n_m2 = van_der_waals_prefactor(c, 2 * ri, 2 * rj);
  pc.vdw_touching_n = van_der_waals_force_at(c, pc.vdw_n_m2, 0.0);
  return pc;
}

template <class P>
LinearRollingVdw::Pair LinearRollingVdw::wall_pair(const P& p, std::size_t i) const {
  const ContactModelDef& c = def_;
  const double ri = p.radius[i];
  Pair pc;
  pc.radius_2_m = ri;  // body 1 is the wall (R1 = 0)
  const PairExtent x = pair_extent(0.0, ri, reach_m_);
  pc.radius_sum_m = x.radius_sum_m;  // R
  pc.reach_m = reach_m_;
  pc.range_sq_m2 = x.range_sq_m2;
  pc.effective_radius_m = x.effective_radius_m;  // Rbar = R for a wall
  const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, kInfinity);
  // eq. 16 with a wall of infinite inertia: I_r = I + m r^2.
  pc.k = touching_coefficients(c, s.kn, s.ks, p.mass[i], ri, p.inertia[i] + p.mass[i] * ri * ri,
                               c.wall_friction, c.wall_rolling_resistance);
  pc.vdw_n_m2 = van_der_waals_prefactor(c, 2 * ri, kInfinity);
  pc.vdw_touching_n = van_der_waals_force_at(c, pc.vdw_n_m2, 0.0);
  return pc;
}

template LinearRollingVdw::Pair LinearRollingVdw::particle_pair(const Particles&, std::size_t,
                                                                std::size_t) const;
template LinearRollingVdw::Pair LinearRollingVdw::wall_pair(const Particles&, std::size_t) const;
template LinearRollingVdw::Pair LinearRollingVdw::particle_pair(const Particles3&, std::size_t,
                                                                std::size_t) const;
template LinearRollingVdw::Pair LinearRollingVdw::wall_pair(const Particles3&, std::size_t) const;

void LinearPairTable::resize(std::size_t n) {
  for (std::vector<double>* field :
       {&kn_, &ks_, &normal_dashpot_, &shear_dashpot_, &rolling_dashpot_, &radius_1_, &radius_2_,
        &vdw_, &vdw_touching_}) {
    field->resize(n);
  }
  shared_set_ = false;
}

void LinearPairTable::set(std::size_t e, const LinearRollingVdwPair& pair) {
  if (!shared_set_) {
    friction_ = pair.k.friction;
    rolling_resistance_ = pair.k.rolling_resistance;
    reach_m_ = pair.reach_m;
    shared_set_ = true;
  } else if (pair.k.friction != friction_ || pair.k.rolling_resistance != rolling_resistance_ ||
             pair.reach_m != reach_m_) {
    throw std::logic_error(
        "LinearPairTable: pairs of one list with different friction, rolling "
        "resistance or reach");
  }
  kn_[e] = pair.k.kn;
  ks_[e] = pair.k.ks;
  normal_dashpot_[e] = pair.k.normal_dashpot;
  shear_dashpot_[e] = pair.k.shear_dashpot;
  rolling_dashpot_[e] = pair.k.rolling_dashpot;
  radius_1_[e] = pair.radius_1_m;
  radius_2_[e] = pair.radius_2_m;
  vdw_[e] = pair.vdw_n_m2;
  vdw_touching_[e] = pair.vdw_touching_n;
  // What the table computes, as particle_pair and wall_pair gave it.
  [[maybe_unused]] const PairExtent x = pair_extent(pair.radius_1_m, pair.radius_2_m, pair.reach_m);
  assert(x.radius_sum_m == pair.radius_sum_m && x.range_sq_m2 == pair.range_sq_m2 &&
         x.effective_radius_m == pair.effective_radius_m &&
         rolling_stiffness(pair.k.ks, x.effective_radius_m) == pair.k.kr);
}

lanes::LinearPairFields LinearPairTable::fields() const {
  return {kn_.data(),
          ks_.data(),
          normal_dashpot_.data(),
          shear_dashpot_.data(),
          rolling_dashpot_.data(),
          radius_1_.data(),
          radius_2_.data(),
          vdw_.data(),
          vdw_touching_.data(),
          friction_,
          rolling_resistance_,
          reach_m_};
}

// The batch loop reads the particles' vectors and the histories as arrays of doubles.
static_assert(sizeof(Vec) == 2 * sizeof(double));
static_assert(sizeof(LinearRollingVdwHistory) == 2 * sizeof(double) &&
              std::is_standard_layout_v<LinearRollingVdwHistory>);

namespace {

// What a batch of particle pairs and one of particle-wall contacts share: entries first ..
// first + out.count of the table, the particles' motion, the histories, the time step, van der
// Waals' constants and the outputs.
template <class Batch>
void fill_batch(Batch& b, const LinearPairTable& table, std::uint32_t first, const Particles& p,
                LinearRollingVdwHistory* history, double dt_s, const ContactModelDef& def,
                ContactLanes& out) {
  if (out.count > ContactLanes::kSize) throw std::logic_error("contact batch too long");
  b.pair = table.fields();
  b.first = first;
  b.count = out.count;
  b.position = p.position.data()->data();
  b.velocity = p.velocity.data()->data();
  b.angular_velocity = p.angular_velocity.data();
  b.history = reinterpret_cast<double*>(history);  // shear, rolling of entry 0, then of 1, ...
  b.dt_s = dt_s;
  b.vdw_cutoff_m = def.vdw_cutoff_m;
  b.min_separation_m = def.min_separation_m;
  b.force_xy = out.force_xy;
  b.torque_1 = out.torque_1;
  b.torque_2 = out.torque_2;
  b.in_range = &out.in_range;
}

// The loop of the path, which the CPU must have.
#if REPOSE_X86_LANES
void run_batch(VectorPath path, const lanes::LinearPairBatch& b) {
  call_for_path<const lanes::LinearPairBatch&>(
      path, lanes::linear_pairs_sse2, lanes::linear_pairs_avx2, lanes::linear_pairs_avx512, b);
}
void run_batch(VectorPath path, const lanes::LinearWallBatch& b) {
  call_for_path<const lanes::LinearWallBatch&>(
      path, lanes::linear_walls_sse2, lanes::linear_walls_avx2, lanes::linear_walls_avx512, b);
}
#else
template <class Batch>
void run_batch(VectorPath, const Batch&) {
  throw DefinitionError("REPOSE_VECTOR_PATH", "this build has no vector path");
}
#endif

}  // namespace

void LinearRollingVdw::particle_contacts(const LinearPairTable& pairs, std::uint32_t first,
                                         const Particles& p, double dt_s, History* history,
                                         VectorPath path, ContactLanes& out) const {
  lanes::LinearPairBatch b;
  fill_batch(b, pairs, first, p, history, dt_s, def_, out);
  b.body_1 = out.body_1;
  b.partner = out.partner;
  b.partner_limit = out.partner_limit;
  b.prefetch = out.prefetch;
  run_batch(path, b);
}

void LinearRollingVdw::wall_contacts(const LinearPairTable& walls, std::uint32_t first,
                                     const Particles& p, const double* wall_geometry, double dt_s,
                                     History* history, VectorPath path, ContactLanes& out) const {
  lanes::LinearWallBatch b;
  fill_batch(b, walls, first, p, history, dt_s, def_, out);
  b.particle = out.body_1;
  b.wall = out.partner;
  b.wall_geometry = wall_geometry;
  run_batch(path, b);
}

void LinearRollingVdw::write_wall_geometry(const std::vector<Wall>& walls,
                                           std::vector<double>& out) {
  out.assign(walls.size() * lanes::kWallFields, 0.0);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    double* const g = out.data() + w * lanes::kWallFields;
    const Vec ab = wall.b - wall.a;  // as Wall::closest_point computes them
    const Vec normal = wall.unit_normal();
    g[0] = wall.a.x();
    g[1] = wall.a.y();
    g[2] = ab.x();
    g[3] = ab.y();
    g[4] = ab.squaredNorm();
    g[5] = wall.velocity.x();
    g[6] = wall.velocity.y();
    g[7] = normal.x();
    g[8] = normal.y();
  }
}

double LinearRollingVdw::stiffest_mode_rad2_s2(double radius_m, double mass_kg,
                                               double inertia_kg_m2, bool with_walls) const {
  SpringStiffness k = spring_stiffness(def_, mass_model_, thickness_m_, radius_m, radius_m);
  if (with_walls) {
    const SpringStiffness kw =
        spring_stiffness(def_, mass_model_, thickness_m_, radius_m, kInfinity);
    k = {std::max(k.kn, kw.kn), std::max(k.ks, kw.ks)};
  }
  const double r2 = radius_m * radius_m;
  return std::max(k.kn / mass_kg, k.ks * (1.0 / mass_kg + r2 / inertia_kg_m2));
}

double LinearRollingVdw::shortest_duration_s(double radius_m, double mass_kg,
                                             bool with_walls) const {
  const double beta = def_.normal_damping_ratio;
  const double damped = std::sqrt(std::max(0.0, 1.0 - beta * beta));
  const auto duration = [damped](double kn, double m_eff) {
    return std::numbers::pi / (std::sqrt(kn / m_eff) * damped);
  };
  double t_c = duration(spring_stiffness(def_, mass_model_, thickness_m_, radius_m, radius_m).kn,
                        0.5 * mass_kg);
  if (with_walls) {
    t_c = std::min(
        t_c, duration(spring_stiffness(def_, mass_model_, thickness_m_, radius_m, kInfinity).kn,
                      mass_kg));
  }
  return t_c;
}

}  // namespace repose::engine
