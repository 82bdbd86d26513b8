// The Hertz-Mindlin law (engine/laws/hertz_mindlin.hpp) against the analytic Hertz and Mindlin
// solutions: the force-overlap curve, a head-on impact's duration, largest overlap and
// restitution, the no-slip tangential stiffness up to the Coulomb limit, and rigid-body rolling;
// then the engine's guarantees (threads, checkpoints) with this law.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "engine/laws/hertz_mindlin.hpp"
#include "engine/time_step.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

constexpr double kG = 9.81;
constexpr double kRadius = 1e-3;                // m
constexpr double kDensity = 1000;               // kg/m^3
constexpr double kE = 1e7, kNu = 0.3;           // particles
constexpr double kWallE = 2e8, kWallNu = 0.25;  // walls, different on purpose

// E* and G* written out here, independently of the law's functions:
// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, 1/G* = 2(2 - nu1)(1 + nu1)/E1 + 2(2 - nu2)(1 + nu2)/E2.
double e_star(double e1, double nu1, double e2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}
double g_star(double e1, double nu1, double e2, double nu2) {
  return 1.0 / (2 * (2 - nu1) * (1 + nu1) / e1 + 2 * (2 - nu2) * (1 + nu2) / e2);
}
double sphere_mass(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * kDensity;
}

engine::WorldDef hertz_world(double restitution) {
  engine::WorldDef def = bare_world(engine::MassModel::sphere);
  def.contact.law = engine::ContactLawKind::hertz_mindlin;
  engine::HertzMindlinDef& h = def.contact.hertz_mindlin;
  h.youngs_modulus_pa = kE;
  h.poisson_ratio = kNu;
  h.wall_youngs_modulus_pa = kWallE;
  h.wall_poisson_ratio = kWallNu;
  h.restitution = restitution;
  return def;
}

engine::ParticleDef sphere(Vec position, Vec velocity = Vec(0, 0), double radius = kRadius) {
  engine::ParticleDef p = particle(position, radius, velocity);
  p.density_kg_m3 = kDensity;
  return p;
}

// F_n = 4/3 E* sqrt(R*) delta^(3/2), Hertz (Johnson 1985, eq. 4.22).
double hertz_force(double es, double r_star, double overlap) {
  return 4.0 / 3.0 * es * std::sqrt(r_star) * std::pow(overlap, 1.5);
}

TEST(HertzMindlin, NormalForceFollowsHertzsCurve) {
  for (double ratio : {1e-4, 1e-3, 1e-2, 5e-2}) {
    const double overlap = ratio * kRadius;
    // Without damping: the world's first step moves the spheres by only ~1e-14 m (the forces of
    // its initial pass over dt = 1 ns), so the force pass sees the given overlaps.
    engine::WorldDef def = hertz_world(1.0);
    def.walls.push_back({"floor", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
    // One sphere on the floor, and far above it a pair of unequal spheres (R and 2R).
    def.particles = {sphere(Vec(0, kRadius - overlap)),
                     sphere(Vec(0.5, 0.5), Vec(0, 0), 2 * kRadius),
                     sphere(Vec(0.5, 0.5 + 3 * kRadius - overlap))};
    def.time_step_s = 1e-9;
    engine::World world(def);
    world.step();
    const double wall_expected = hertz_force(e_star(kE, kNu, kWallE, kWallNu), kRadius, overlap);
    EXPECT_NEAR(-world.wall_forces()[0].y(), wall_expected, 1e-8 * wall_expected)
        << "ratio " << ratio;
    // The pair of unequal spheres (R* = 2/3 R), read from the upper sphere's contact force.
    const double pair_expected =
        hertz_force(e_star(kE, kNu, kE, kNu), 2.0 / 3.0 * kRadius, overlap);
    const auto& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] != 2) continue;
      EXPECT_NEAR(p.contact_force[i].y(), pair_expected, 1e-8 * pair_expected) << "ratio " << ratio;
    }
  }
}

struct Impact {
  double restitution;
  double duration_s;
  double max_overlap_m;
};

// Two equal spheres meeting head-on at relative speed 2 v (or one sphere on the floor at v),
// resolved by about 2,000 steps.
Impact impact(double restitution, double speed, bool against_wall) {
  engine::WorldDef def = hertz_world(restitution);
  def.contact.hertz_mindlin.wall_restitution = restitution;
  def.contact.hertz_mindlin.impact_speed_m_s = against_wall ? speed : 2 * speed;
  const double gap = 1e-7;
  double m_star, es, r_star, v;
  if (against_wall) {
    def.walls.push_back({"floor", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
    def.particles = {sphere(Vec(0, kRadius + gap), Vec(0, -speed))};
    m_star = sphere_mass(kRadius);
    es = e_star(kE, kNu, kWallE, kWallNu);
    r_star = kRadius;
    v = speed;
  } else {
    def.particles = {sphere(Vec(-kRadius - gap, 0), Vec(speed, 0)),
                     sphere(Vec(kRadius + gap, 0), Vec(-speed, 0))};
    m_star = 0.5 * sphere_mass(kRadius);
    es = e_star(kE, kNu, kE, kNu);
    r_star = 0.5 * kRadius;
    v = 2 * speed;
  }
  // Hertz's undamped duration, 2.9432 delta_max / v, delta_max from 1/2 m* v^2 = 8/15 E* sqrt(R*)
  // delta^(5/2).
  const double delta_max = std::pow(15 * m_star * v * v / (16 * es * std::sqrt(r_star)), 0.4);
  def.time_step_s = 2.9432 * delta_max / v / 2000;
  engine::World world(def);
  Impact out{0, 0, 0};
  std::int64_t touching_steps = 0;
  bool started = false;
  for (int s = 0; s < 1000000; ++s) {
    world.step();
    const auto contacts = world.contacts();
    if (!contacts.empty()) {
      started = true;
      ++touching_steps;
      out.max_overlap_m = std::max(out.max_overlap_m, contacts[0].overlap_m);
    } else if (started) {
      break;
    }
  }
  const auto& vel = world.particles().velocity;
  out.restitution = against_wall ? vel[0].y() / speed : (vel[1].x() - vel[0].x()) / v;
  out.duration_s = static_cast<double>(touching_steps) * world.time_step_s();
  return out;
}

TEST(HertzMindlin, UndampedImpactLastsHertzsDurationAndReachesItsOverlap) {
  for (bool wall : {false, true}) {
    const double speed = 0.05;
    const double m_star = wall ? sphere_mass(kRadius) : 0.5 * sphere_mass(kRadius);
    const double es = wall ? e_star(kE, kNu, kWallE, kWallNu) : e_star(kE, kNu, kE, kNu);
    const double r_star = wall ? kRadius : 0.5 * kRadius;
    const double v = wall ? speed : 2 * speed;
    const double delta_max = std::pow(15 * m_star * v * v / (16 * es * std::sqrt(r_star)), 0.4);
    const Impact got = impact(1.0, speed, wall);
    EXPECT_NEAR(got.restitution, 1.0, 1e-4) << (wall ? "wall" : "pair");
    EXPECT_NEAR(got.max_overlap_m, delta_max, 1e-3 * delta_max) << (wall ? "wall" : "pair");
    const double duration = 2.9432 * delta_max / v;
    EXPECT_NEAR(got.duration_s, duration, 2e-3 * duration) << (wall ? "wall" : "pair");
    // The law's own duration, which the time step check uses, is the same formula.
    EXPECT_NEAR(engine::hertz_contact_duration_s(es, r_star, m_star, v), duration, 1e-4 * duration);
  }
}

TEST(HertzMindlin, RestitutionEqualsTheInputAtAnyImpactSpeed) {
  for (double e : {0.3, 0.5, 0.7, 0.9}) {
    for (double speed : {0.01, 0.5}) {
      for (bool wall : {false, true}) {
        const Impact got = impact(e, speed, wall);
        EXPECT_NEAR(got.restitution, e, 0.01 * e)
            << "e " << e << ", speed " << speed << (wall ? ", wall" : ", pair");
      }
    }
  }
}

// Two equal spheres, body 2 at a chosen approach: the law evaluated directly.
struct StaticPair {
  engine::Particles p;
  StaticPair() {
    const double m = sphere_mass(kRadius);
    for (int k = 0; k < 2; ++k) {
      p.position.push_back(Vec(0, 0));
      p.velocity.push_back(Vec(0, 0));
      p.angular_velocity.push_back(0);
      p.radius.push_back(kRadius);
      p.mass.push_back(m);
      p.inertia.push_back(0.4 * m * kRadius * kRadius);
      p.inverse_mass.push_back(1 / m);
    }
  }
  // Body 2 on the x axis at approach delta (n = +x).
  void place(double overlap) { p.position[1] = Vec(2 * kRadius - overlap, 0); }
  // The normal force on body 2 (repulsive positive) at approach delta; false: out of range.
  bool normal_force(const engine::HertzMindlin& law, double overlap,
                    engine::HertzMindlin::History& history, double& force) {
    place(overlap);
    const engine::HertzMindlin::Pair pair = law.particle_pair(p, 0, 1);
    engine::ContactForce out;
    const bool listed = law.particle_contact(pair, p.position[1], p, 0, 1, 1e-7, history, out);
    force = out.force_on_2.x();
    return listed;
  }
};

// A contact held at a fixed overlap while body 2 slides past body 1 at a constant speed: the law
// evaluated directly, step by step.
TEST(HertzMindlin, TangentialForceFollowsMindlinsStiffnessUpToTheCoulombLimit) {
  engine::WorldDef def = hertz_world(1.0);  // no damping: the spring alone
  def.contact.friction = 0.4;
  const engine::HertzMindlin law(def);
  const double overlap = 1e-2 * kRadius, slip_speed = 1e-2, dt = 1e-6;
  StaticPair spheres;
  spheres.place(overlap);
  engine::Particles& p = spheres.p;
  const Vec n(1, 0), t = engine::perpendicular(n);
  p.velocity[1] = slip_speed * t;
  const engine::HertzMindlin::Pair pair = law.particle_pair(p, 0, 1);
  const Vec branch = p.position[1] - p.position[0];
  const double r_star = 0.5 * kRadius;
  const double s_t = 8 * g_star(kE, kNu, kE, kNu) * std::sqrt(r_star * overlap);
  const double limit = 0.4 * hertz_force(e_star(kE, kNu, kE, kNu), r_star, overlap);
  engine::HertzMindlin::History history;
  bool slid = false;
  for (int k = 1; k <= 2000; ++k) {
    engine::ContactForce out;
    ASSERT_TRUE(law.particle_contact(pair, branch, p, 0, 1, dt, history, out));
    const double tangential = out.force_on_2.dot(t);
    const double elastic = s_t * k * slip_speed * dt;  // F_t = S_t u_t, u_t = k v dt
    if (elastic < limit) {
      EXPECT_NEAR(-tangential, elastic, 1e-9 * elastic) << "step " << k;
    } else {
      slid = true;
      EXPECT_NEAR(-tangential, limit, 1e-12 * limit) << "step " << k;
    }
  }
  EXPECT_TRUE(slid) << "the test must reach the Coulomb limit";
  // Reversed, the contact unloads from the limit at the spring's slope: the slip rescaled u_t to
  // mu F_n / S_t (without the rescaling it would stay at the limit).
  p.velocity[1] = -slip_speed * t;
  engine::ContactForce out;
  ASSERT_TRUE(law.particle_contact(pair, branch, p, 0, 1, dt, history, out));
  const double unloaded = limit - s_t * slip_speed * dt;
  EXPECT_NEAR(-out.force_on_2.dot(t), unloaded, 1e-9 * limit);
}

// The tangential dashpot: -2 sqrt(5/6) beta sqrt(S_t m*) v_t on the first step of a slip.
TEST(HertzMindlin, TangentialDashpotIsTsujis) {
  const double e = 0.5;
  engine::WorldDef def = hertz_world(e);
  def.contact.friction = 10;  // far from sliding
  const engine::HertzMindlin law(def);
  const double overlap = 1e-2 * kRadius, slip_speed = 1e-3, dt = 1e-7;
  const double m = sphere_mass(kRadius);
  StaticPair spheres;
  spheres.place(overlap);
  engine::Particles& p = spheres.p;
  const Vec n(1, 0), t = engine::perpendicular(n);
  p.velocity[1] = slip_speed * t;
  const engine::HertzMindlin::Pair pair = law.particle_pair(p, 0, 1);
  engine::HertzMindlin::History history;
  engine::ContactForce out;
  ASSERT_TRUE(law.particle_contact(pair, p.position[1] - p.position[0], p, 0, 1, dt, history, out));
  const double s_t = 8 * g_star(kE, kNu, kE, kNu) * std::sqrt(0.5 * kRadius * overlap);
  const double beta =
      std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
  const double dashpot = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(s_t * 0.5 * m);
  const double expected = -(s_t * slip_speed * dt + dashpot * slip_speed);
  EXPECT_NEAR(out.force_on_2.dot(t), expected, 1e-9 * std::abs(expected));
}

// A sphere at its Hertz equilibrium overlap on a plate: delta = (3 m g / (4 E* sqrt(R)))^(2/3).
engine::WorldDef sphere_on_plate(Vec gravity, Vec velocity, double omega) {
  engine::WorldDef def = hertz_world(0.5);
  def.gravity = gravity;
  def.walls.push_back({"plate", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
  const double weight = sphere_mass(kRadius) * gravity.norm();
  const double overlap =
      std::pow(3 * weight / (4 * e_star(kE, kNu, kWallE, kWallNu) * std::sqrt(kRadius)), 2.0 / 3.0);
  engine::ParticleDef p = sphere(Vec(0, kRadius - overlap), velocity);
  p.angular_velocity = omega;
  def.particles = {p};
  return def;
}

TEST(HertzMindlin, SlidingSphereRollsAtFiveSeventhsOfItsSpeed) {
  const double mu = 0.3, v0 = 0.1;
  engine::WorldDef def = sphere_on_plate(Vec(0, -kG), Vec(v0, 0), 0.0);
  def.contact.wall_friction = mu;
  engine::World world(def);
  // Sliding lasts t_s = 2 v0 / (7 mu g) for a sphere (I = 2/5 m R^2), decelerating at mu g.
  const double t_slide = 2 * v0 / (7 * mu * kG);
  while (world.time_s() < 0.5 * t_slide) world.step();
  EXPECT_NEAR(world.particles().velocity[0].x(), v0 - mu * kG * world.time_s(),
              0.01 * (mu * kG * world.time_s()));
  while (world.time_s() < 3 * t_slide) world.step();
  EXPECT_NEAR(world.particles().velocity[0].x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(world.particles().velocity[0].x() + world.particles().angular_velocity[0] * kRadius,
              0.0, 1e-3 * v0);
}

constexpr engine::RollingModel kRollingModels[] = {
    engine::RollingModel::rrlinear, engine::RollingModel::epsd, engine::RollingModel::epsd2,
    engine::RollingModel::cdt};

// How far a sphere on an incline of slope tan_theta travels in duration_s from rest, with ample
// friction and rolling resistance mu_r of the given model.
double incline_travel(engine::RollingModel model, double mu_r, double tan_theta,
                      double duration_s) {
  engine::WorldDef def = sphere_on_plate(incline_gravity(kG, tan_theta), Vec(0, 0), 0.0);
  def.contact.hertz_mindlin.rolling_model = model;
  return travel_on_plate(def, mu_r, duration_s);
}

TEST(HertzMindlin, EachRollingModelHoldsASphereBelowMuRAndRollsAboveIt) {
  const double mu_r = 0.3, duration = 0.1;
  for (const engine::RollingModel model : kRollingModels) {
    // Below the threshold the spring models hold the sphere; the constant torque has no spring
    // and chatters about rest (its moment flips with the sign of the spin), so it creeps at most.
    const double below = incline_travel(model, mu_r, 0.8 * mu_r, duration);
    const double hold = model == engine::RollingModel::cdt ? 1e-2 : 1e-3;
    EXPECT_LT(std::abs(below), hold * kRadius) << engine::to_string(model);
    // Above it, a = 5/7 g (sin theta - mu_r cos theta) with I = 2/5 m R^2.
    const double tan_theta = 1.25 * mu_r, theta = std::atan(tan_theta);
    const double expected =
        0.5 * (5.0 / 7.0) * kG * (std::sin(theta) - mu_r * std::cos(theta)) * duration * duration;
    EXPECT_NEAR(incline_travel(model, mu_r, tan_theta, duration), expected, 0.02 * expected)
        << engine::to_string(model);
  }
}

TEST(HertzMindlin, EachRollingModelStopsARollingSphereAfterTheAnalyticDistance) {
  const double mu_r = 0.2, v0 = 0.05;
  for (const engine::RollingModel model : kRollingModels) {
    engine::WorldDef def = sphere_on_plate(Vec(0, -kG), Vec(v0, 0), -v0 / kRadius);
    def.contact.hertz_mindlin.rolling_model = model;
    def.contact.wall_friction = 1.0;
    def.contact.wall_rolling_resistance = mu_r;
    engine::World world(def);
    // The moment mu_r R m g decelerates a rolling sphere at 5/7 mu_r g.
    const double expected = v0 * v0 / (2 * (5.0 / 7.0) * mu_r * kG);
    while (world.particles().velocity[0].x() > 0 && world.time_s() < 1.0) world.step();
    EXPECT_NEAR(world.particles().position[0].x(), expected, 0.02 * expected)
        << engine::to_string(model);
  }
}

engine::WorldDef jkr_world(double work_of_adhesion) {
  engine::WorldDef def = hertz_world(0.5);
  def.contact.hertz_mindlin.cohesion_model = engine::CohesionModel::jkr;
  def.contact.hertz_mindlin.work_of_adhesion_j_m2 = work_of_adhesion;
  def.particles = {sphere(Vec(0, 0))};
  return def;
}

// One step of each rolling model on a pair held at a fixed overlap and spun in opposite senses
// (w1 = -w2 = w: no slip at the contact point, relative spin 2 w): the moment on body 1 against
// each model's formula, below the limit and at it.
TEST(HertzMindlin, EachRollingModelsMomentIsItsFormula) {
  const double overlap = 1e-2 * kRadius, dt = 1e-6, mu_r = 0.3, eta_r = 0.4;
  const double m = sphere_mass(kRadius), r_bar = 0.5 * kRadius;
  const double es = e_star(kE, kNu, kE, kNu), gs = g_star(kE, kNu, kE, kNu);
  const double a = std::sqrt(r_bar * overlap);
  const double f_n = hertz_force(es, r_bar, overlap), limit = mu_r * r_bar * f_n;
  const double inertia_r = 0.5 * 1.4 * m * kRadius * kRadius;  // eq. 16 for equal spheres
  for (const engine::RollingModel model : kRollingModels) {
    engine::WorldDef def = hertz_world(1.0);
    def.contact.friction = 1.0;
    def.contact.rolling_resistance = mu_r;
    def.contact.rolling_damping_ratio = eta_r;
    def.contact.hertz_mindlin.rolling_model = model;
    const engine::HertzMindlin law(def);
    const double k_r = model == engine::RollingModel::epsd
                           ? 2.25 * (4.0 / 3.0 * es * a) * mu_r * mu_r * r_bar * r_bar
                           : 8 * gs * a * r_bar * r_bar;
    for (const double w : {1e-3, 1e3}) {  // far below the limit in one step, and beyond it
      StaticPair spheres;
      spheres.place(overlap);
      spheres.p.angular_velocity[0] = w;
      spheres.p.angular_velocity[1] = -w;
      const engine::HertzMindlin::Pair pair = law.particle_pair(spheres.p, 0, 1);
      engine::HertzMindlin::History history;
      engine::ContactForce out;
      ASSERT_TRUE(
          law.particle_contact(pair, spheres.p.position[1], spheres.p, 0, 1, dt, history, out));
      const double spring = -k_r * 2 * w * dt;
      double expected = 0;
      switch (model) {
        case engine::RollingModel::rrlinear:
          expected = std::max(spring - eta_r * std::sqrt(inertia_r * k_r) * 2 * w, -limit);
          break;
        case engine::RollingModel::epsd:
          expected =
              spring < -limit ? -limit : spring - 2 * eta_r * std::sqrt(inertia_r * k_r) * 2 * w;
          break;
        case engine::RollingModel::epsd2:
          expected = std::max(spring, -limit);
          break;
        case engine::RollingModel::cdt:
          expected = -limit;
          break;
      }
      EXPECT_NEAR(out.torque_1, expected, 1e-9 * std::abs(expected))
          << engine::to_string(model) << ", w " << w;
      EXPECT_EQ(out.torque_2, -out.torque_1) << "no slip: only the rolling moment";
    }
  }
}

TEST(HertzMindlin, JkrContactRadiusSolvesJohnsonsApproach) {
  const double r_star = 0.5 * kRadius, es = e_star(kE, kNu, kE, kNu), w = 0.05;
  const double delta_c = 0.75 * std::cbrt(std::pow(std::numbers::pi * w, 2) * r_star / (es * es));
  for (double ratio : {-0.999, -0.5, 0.0, 1.0, 10.0, 1e3, 1e5}) {
    const double delta = ratio * delta_c;
    const double a = engine::jkr_contact_radius_m(delta, r_star, es, w);
    // delta = a^2 / R* - sqrt(2 pi w a / E*), Johnson (1985) eq. 5.60.
    const double back = a * a / r_star - std::sqrt(2 * std::numbers::pi * w * a / es);
    EXPECT_NEAR(back, delta, 1e-9 * (std::abs(delta) + delta_c)) << "delta / delta_c " << ratio;
  }
}

TEST(HertzMindlin, JkrPullsOffAtThreeHalvesPiWRAndBreaksAtMinusDeltaC) {
  const double w = 0.05;
  const engine::HertzMindlin law(jkr_world(w));
  const double r_star = 0.5 * kRadius, es = e_star(kE, kNu, kE, kNu);
  const double f_c = 1.5 * std::numbers::pi * w * r_star;  // 3/2 pi w R*
  const double delta_c = 0.75 * std::cbrt(std::pow(std::numbers::pi * w, 2) * r_star / (es * es));
  StaticPair pair;
  engine::HertzMindlin::History history;
  double force = 0;
  // Approaching, inside -delta_c but not yet touching: no contact, no force.
  ASSERT_TRUE(pair.normal_force(law, -0.5 * delta_c, history, force));
  EXPECT_EQ(force, 0.0);
  EXPECT_EQ(history.jkr_bonded, 0.0);
  // Touching: the contact forms; at delta = 0 the force is -8/9 F_c.
  ASSERT_TRUE(pair.normal_force(law, 0.0, history, force));
  EXPECT_EQ(history.jkr_bonded, 0.0) << "delta = 0 does not touch";
  ASSERT_TRUE(pair.normal_force(law, 1e-3 * delta_c, history, force));
  EXPECT_EQ(history.jkr_bonded, 1.0);
  ASSERT_TRUE(pair.normal_force(law, 0.0, history, force));
  EXPECT_NEAR(force, -8.0 / 9.0 * f_c, 1e-9 * f_c);
  // Pulled apart slowly from 20 delta_c: the least force is -F_c, and just before -delta_c the
  // force approaches -5/9 F_c.
  double least = 0, last = 0;
  const int steps = 200000;
  for (int k = 0; k <= steps; ++k) {
    const double delta = 20 * delta_c - (21 * delta_c) * k / steps * (1 - 1e-9);
    ASSERT_TRUE(pair.normal_force(law, delta, history, force));
    least = std::min(least, force);
    last = force;
  }
  EXPECT_NEAR(least, -f_c, 1e-6 * f_c);
  EXPECT_NEAR(last, -5.0 / 9.0 * f_c, 1e-3 * f_c);
  EXPECT_EQ(history.jkr_bonded, 1.0);
  // Beyond -delta_c it breaks, and does not form again until the spheres touch.
  ASSERT_TRUE(pair.normal_force(law, -1.001 * delta_c, history, force));
  EXPECT_EQ(force, 0.0);
  EXPECT_EQ(history.jkr_bonded, 0.0);
  ASSERT_TRUE(pair.normal_force(law, -0.5 * delta_c, history, force));
  EXPECT_EQ(force, 0.0);
}

// A sphere hanging under a ceiling by JKR adhesion: it holds while its weight is below the
// pull-off force 3/2 pi w R (load control), and falls when it is above.
TEST(HertzMindlin, JkrHoldsAHangingSphereLighterThanThePullOffForce) {
  const double weight = sphere_mass(kRadius) * kG;
  // F_c / m g: 1.25 holds, 0.8 falls; both sides of 1 (and the displacement-controlled break at
  // 5/9 F_c would let the first fall too).
  for (const double ratio : {1.25, 0.8}) {
    const double w = ratio * weight / (1.5 * std::numbers::pi * kRadius);
    engine::WorldDef def = jkr_world(w);
    def.gravity = Vec(0, -kG);
    def.contact.hertz_mindlin.restitution = 0.3;
    def.contact.hertz_mindlin.impact_speed_m_s = 0.1;
    def.walls.push_back({"ceiling", Vec(1, 0), Vec(-1, 0), Vec(0, 0)});
    def.particles = {sphere(Vec(0, -kRadius + 1e-8))};
    engine::World world(def);
    while (world.time_s() < 0.05) world.step();
    const double drop = -kRadius - world.particles().position[0].y();
    if (ratio > 1) {
      EXPECT_LT(std::abs(drop), 1e-3 * kRadius) << "F_c = 1.25 m g must hold the sphere";
    } else {
      EXPECT_GT(drop, kRadius) << "F_c = 0.8 m g must let the sphere fall";
    }
  }
}

TEST(HertzMindlin, SimplifiedJkrAttractsByTheEnergyDensityTimesTheIntersectionArea) {
  engine::WorldDef def = hertz_world(1.0);
  const double k = 2e5;  // J/m^3
  def.contact.hertz_mindlin.cohesion_model = engine::CohesionModel::sjkr;
  def.contact.hertz_mindlin.cohesion_energy_density_j_m3 = k;
  def.particles = {sphere(Vec(0, 0))};
  const engine::HertzMindlin law(def);
  StaticPair pair;
  engine::HertzMindlin::History history;
  const double overlap = 1e-2 * kRadius, r_star = 0.5 * kRadius, d = 2 * kRadius - overlap;
  double force = 0;
  ASSERT_TRUE(pair.normal_force(law, overlap, history, force));
  // Intersection circle of two equal spheres d apart: radius^2 = R^2 - d^2 / 4.
  const double area = std::numbers::pi * (kRadius * kRadius - 0.25 * d * d);
  const double expected = hertz_force(e_star(kE, kNu, kE, kNu), r_star, overlap) - k * area;
  EXPECT_NEAR(force, expected, 1e-9 * std::abs(expected));
  // Apart, it does not act (no reach: the pair is not even listed).
  EXPECT_FALSE(pair.normal_force(law, -1e-9, history, force));
}

TEST(HertzMindlin, DiskMassModelIsRefused) {
  engine::WorldDef def = hertz_world(0.5);
  def.mass_model = engine::MassModel::disk;
  def.particles = {sphere(Vec(0, 0))};
  try {
    engine::World world(def);
    FAIL() << "a disk world with Hertz-Mindlin must be refused";
  } catch (const engine::DefinitionError& e) {
    EXPECT_EQ(e.field(), "contact.law");
  }
}

// busy_box (engine_scenes.hpp) with spheres and Hertz-Mindlin: rebuilds, renumbering, deletions,
// wall contacts, van der Waals and rolling resistance within the run.
engine::WorldDef busy_hertz_box() {
  engine::WorldDef def = busy_box();
  def.mass_model = engine::MassModel::sphere;
  def.contact.law = engine::ContactLawKind::hertz_mindlin;
  def.contact.hertz_mindlin.youngs_modulus_pa = 1e6;
  def.contact.hertz_mindlin.restitution = 0.4;
  def.contact.hertz_mindlin.impact_speed_m_s = 5;
  return def;
}

// The same box with JKR adhesion and epsd rolling: bonded contacts and stretched necks carried
// through rebuilds, renumbering, threads and checkpoints.
engine::WorldDef busy_jkr_box() {
  engine::WorldDef def = busy_hertz_box();
  def.contact.hamaker_j = 0;
  def.contact.hertz_mindlin.cohesion_model = engine::CohesionModel::jkr;
  def.contact.hertz_mindlin.work_of_adhesion_j_m2 = 0.05;
  def.contact.hertz_mindlin.rolling_model = engine::RollingModel::epsd;
  return def;
}

TEST(HertzMindlin, TrajectoryIsBitIdenticalForAnyNumberOfThreads) {
  for (const engine::WorldDef& def : {busy_hertz_box(), busy_jkr_box()}) {
    engine::World one(def), two(def);
    EXPECT_EQ(one.law(), engine::ContactLawKind::hertz_mindlin);
    two.set_threads(2);
    one.run(3000);
    two.run(3000);
    EXPECT_GT(one.observe().contact_count, 100u);
    expect_same(
        snapshot(one), snapshot(two),
        std::string("2 threads, ") + engine::to_string(def.contact.hertz_mindlin.cohesion_model));
  }
}

TEST(HertzMindlin, ARestoredWorldContinuesTheTrajectoryBitForBit) {
  for (const engine::WorldDef& def : {busy_hertz_box(), busy_jkr_box()}) {
    engine::World straight(def);
    straight.run(1500);
    const std::string saved = straight.save_state();
    straight.run(1500);
    engine::World restored(def);
    restored.restore_state(saved);
    restored.run(1500);
    expect_same(
        snapshot(straight), snapshot(restored),
        std::string("restored, ") + engine::to_string(def.contact.hertz_mindlin.cohesion_model));
  }
}

// A checkpoint records its contact law: the state of a Hertz-Mindlin world is refused by a world
// of the linear law with the same particles and walls, naming both laws, and changes nothing.
TEST(HertzMindlin, AStateOfAnotherContactLawIsRefusedNamingBothLaws) {
  engine::WorldDef def = busy_hertz_box();
  engine::World hertz(def);
  hertz.run(100);
  def.contact.law = engine::ContactLawKind::linear;
  engine::World linear(def);
  EXPECT_EQ(linear.law(), engine::ContactLawKind::linear);
  const std::uint64_t before = linear.state_hash();
  try {
    linear.restore_state(hertz.save_state());
    FAIL() << "restored the state of another contact law";
  } catch (const engine::DefinitionError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("saved by a world of the hertz_mindlin contact law"), std::string::npos)
        << message;
    EXPECT_NE(message.find("this world's is linear"), std::string::npos) << message;
  }
  EXPECT_EQ(linear.state_hash(), before);
}

}  // namespace
}  // namespace repose::test
