#include "study/export/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/laws/linear_rolling_vdw3.hpp"
#include "engine/mass_model.hpp"
#include "engine/time_step.hpp"
#include "study/aor/aor_test.hpp"
#include "study/export/lammps_data.hpp"
#include "study/export/lammps_granular.hpp"
#include "study/export/lammps_hertz_mindlin.hpp"

namespace repose::study {

namespace {

// A number as the deck writes it: ten significant digits.
std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// What LAMMPS's granular styles cannot run: ConfigError naming the key and the reason.
void refuse_unmappable(const TestConfig& config) {
  const engine::ContactModelDef& c = config.material.contact;
  auto refuse = [&config](const std::string& key, double value, const std::string& why) {
    std::ostringstream s;
    s << config.where(key) << " = " << value << " cannot be exported to LAMMPS: " << why << "; set "
      << key << " = 0 to export (the LAMMPS run then lacks it)";
    throw ConfigError(s.str());
  };
  const bool linear = c.law == engine::ContactLawKind::linear;
  if (!linear) refuse_unmappable_hertz_mindlin(config);
  if (c.hamaker_j > 0) {
    refuse("material.hamaker", c.hamaker_j,
           "LAMMPS's granular pair style has no van der Waals (Hamaker) law (its JKR and DMT "
           "cohesion models are contact adhesion, another model)");
  }
  if (config.material.damping.local > 0) {
    refuse("material.local_damping", config.material.damping.local,
           "LAMMPS has no Cundall local damping");
  }
  if (config.material.damping.global_rate_per_s > 0) {
    refuse("material.global_damping", config.material.damping.global_rate_per_s,
           "LAMMPS's fix viscous damps with one coefficient, not in proportion to each mass");
  }
  // Hertz-Mindlin's epsd2 has no rolling dashpot: it does not read material.rolling_damping. The
  // linear law's maps onto SDS's gamma_roll (contact_model).
  const bool rolling_dashpot =
      !linear && c.hertz_mindlin.rolling_model != engine::RollingModel::epsd2;
  if (rolling_dashpot && c.rolling_damping_ratio > 0) {
    refuse("material.rolling_damping", c.rolling_damping_ratio,
           "Hertz-Mindlin's rolling stiffness, and so eq. 14's critical rolling damping, varies "
           "with the overlap, and SDS's k_roll and gamma_roll are constants");
  }
  if (linear && c.shear_damping_ratio > 0 && c.normal_damping_ratio <= 0) {
    refuse("material.shear_damping", c.shear_damping_ratio,
           "LAMMPS's shear dashpot is a multiple of the normal one, which material.normal_damping "
           "= 0 switches off");
  }
}

// The fill's particles' radii (m): the disks', or in space the spheres'.
std::vector<double> fill_radii(const AorFill& fill) {
  std::vector<double> r;
  for (const DepositedDisk& d : fill.disks) r.push_back(d.radius_m);
  for (const DepositedSphere& s : fill.spheres) r.push_back(s.radius_m);
  return r;
}

// The fill's mean mass m (kg) and mean I + m r^2 (kg m^2, eq. 16's rolling inertia of a particle
// about its contact point) under the mass model.
struct MeanInertia {
  double mass_kg = 0;
  double rolling_kg_m2 = 0;
};
MeanInertia mean_inertia(const TestConfig& config, const std::vector<double>& radii) {
  MeanInertia mean;
  for (double r : radii) {
    const engine::MassProperties m = engine::mass_properties(
        config.material.mass_model, r, config.material.density_kg_m3, config.material.thickness_m);
    mean.mass_kg += m.mass_kg;
    mean.rolling_kg_m2 += m.inertia_kg_m2 + m.mass_kg * r * r;
  }
  mean.mass_kg /= static_cast<double>(radii.size());
  mean.rolling_kg_m2 /= static_cast<double>(radii.size());
  return mean;
}

// The LAMMPS model of particle-particle (wall = false) or particle-wall contacts: springs of the
// mean particle (radius r_mean), damping at the mean pair (m_eff = m/2 of the fill's mean mass,
// or m against a wall; the rolling dashpot's I_r from the fill's mean I + m r^2 likewise).
LammpsGranular contact_model(const TestConfig& config, double r_mean, const MeanInertia& mean,
                             bool wall) {
  const engine::ContactModelDef& c = config.material.contact;
  const double partner = wall ? std::numeric_limits<double>::infinity() : r_mean;
  const engine::SpringStiffness k = engine::spring_stiffness(
      c, config.material.mass_model, config.material.thickness_m, r_mean, partner);
  LammpsGranular m;
  m.kn_n_per_m = k.kn;
  m.kt_n_per_m = k.ks;
  m.eta_n0_per_s = mass_velocity_damping_per_s(c.normal_damping_ratio, k.kn,
                                               wall ? mean.mass_kg : 0.5 * mean.mass_kg);
  // Repose's shear dashpot 2 beta_s sqrt(m ks) = xgammat 2 beta_n sqrt(m kn).
  m.xgammat = c.normal_damping_ratio > 0
                  ? c.shear_damping_ratio / c.normal_damping_ratio * std::sqrt(k.ks / k.kn)
                  : 0.0;
  m.friction = wall ? c.wall_friction : c.friction;
  m.k_roll_n_per_m = k.ks;
  // Eq. 14's rolling dashpot C_r = eta_r sqrt(I_r k_r) with k_r = ks Rbar^2, and I_r of eq. 16 at
  // the mean pair ((I + m r^2) / 2 of the fill's mean I + m r^2; against a wall all of it). SDS
  // damps the rolling velocity Reff (w1 - w2) x n with gamma_roll and applies its torque at the
  // lever Reff (Reff = Rbar), so C_r = gamma_roll Rbar^2.
  const double rbar = wall ? r_mean : 0.5 * r_mean;
  const double inertia_r = wall ? mean.rolling_kg_m2 : 0.5 * mean.rolling_kg_m2;
  m.gamma_roll =
      c.rolling_damping_ratio * std::sqrt(inertia_r * k.ks * rbar * rbar) / (rbar * rbar);
  m.rolling_resistance = wall ? c.wall_rolling_resistance : c.rolling_resistance;
  return m;
}

// What the LAMMPS run of the linear law does differently from Repose's, in words.
std::vector<std::string> approximations(const TestConfig& config, const LammpsGranular& pair,
                                        const LammpsGranular& wall) {
  std::vector<std::string> w;
  const bool sizes = config.psd.max_m > config.psd.min_m;
  const engine::ContactModelDef& c = config.material.contact;
  if (c.stiffness_input == engine::StiffnessInput::modulus && sizes) {
    std::ostringstream s;
    s << "material.effective_modulus: Repose's kn = A E*/L depends on the pair's radii; LAMMPS's "
         "hooke model has one kn, that of two equal "
      << (config.test.dimensions == 3 ? "spheres" : "disks") << " of the mean radius ("
      << pair.kn_n_per_m << " N/m; walls " << wall.kn_n_per_m
      << " N/m); give material.normal_stiffness and material.shear_stiffness for an exact "
         "mapping";
    w.push_back(s.str());
  }
  if (c.normal_damping_ratio > 0 && sizes) {
    w.push_back(
        "material.normal_damping: Repose's dashpot is 2 beta sqrt(m_eff kn) per contact; "
        "LAMMPS's mass_velocity damping uses one eta_n0 for all, set at the mean pair, so small "
        "and large pairs are damped a little differently");
  }
  if (c.rolling_damping_ratio > 0 && sizes) {
    w.push_back(
        "material.rolling_damping: Repose's rolling dashpot is eta_r sqrt(I_r k_r) per contact "
        "(eq. 14); LAMMPS's SDS gamma_roll is one value for all, set at the mean pair (" +
        number(pair.gamma_roll) + " N s/m; walls " + number(wall.gamma_roll) + " N s/m)");
  }
  return w;
}

// Whole check intervals of steps_per_check steps covering limit_s, as PhaseRunner::run runs.
long phase_steps(double limit_s, long steps_per_check, double dt_s) {
  const double intervals = std::ceil(limit_s / (static_cast<double>(steps_per_check) * dt_s));
  return std::max(1L, static_cast<long>(intervals)) * steps_per_check;
}

// What the deck is built from: the fill, the models, the time step and the geometry.
struct DeckPlan {
  AorFill fill;
  bool space = false;                  // test.dimensions = 3: spheres in a tube
  std::vector<double> radii;           // the fill's, m
  std::string model_legend;            // comment lines on the models' arguments
  std::string pair_model, wall_model;  // pair_coeff's and fix wall/gran's arguments
  double dt_s = 0;
  long steps_per_check = 1;
  double wall_thickness_m = 0;  // of the thin blocks (in 3D the plate) standing for Repose's walls
  double r_mean_m = 0;
  std::vector<std::string> warnings;
  // What the deck calls its particles.
  const char* noun() const { return space ? "sphere" : "disk"; }
};

// The deck's opening: units, the particles, their mass model, the contact models.
void write_model(std::ostream& in, const TestConfig& config, const DeckPlan& plan) {
  const bool disk = config.material.mass_model == engine::MassModel::disk;
  in << "units si\ndimension " << (plan.space ? "3" : "2") << "\natom_style sphere\nboundary f f "
     << (plan.space ? "f" : "p") << "\ncomm_modify vel yes\n"
     << "read_data " << kLammpsDataFile << "\n";
  if (disk) {
    in << "# disk mass model: m = rho t pi r^2, I = m r^2 / 2 (nve/sphere disc)\n"
       << "set group all density/disc "
       << config.material.density_kg_m3 * config.material.thickness_m << "\n";
  } else {
    in << "# sphere mass model: m = 4/3 pi r^3 rho (read_data's density), I = 2/5 m r^2\n";
  }
  in << plan.model_legend << "variable pair_model string \"" << plan.pair_model << "\"\n"
     << "variable wall_model string \"" << plan.wall_model << "\"\n"
     << "pair_style granular\npair_coeff * * ${pair_model}\n";
}

// The lift: the cylinder's walls move up by v_lift, V (t - lift_start) until lift_end.
void write_lift_variables(std::ostream& in, const TestConfig& config) {
  in << "variable V equal " << config.test.lift_speed_m_s << "  # test.lift_speed, m/s\n"
     << "variable lift_start equal 1e30\nvariable lift_end equal 1e30\n"
     << "variable lift equal \"v_V*((time-v_lift_start)*(time>v_lift_start)-(time-v_lift_end)*"
        "(time>v_lift_end))\"\n";
}

// The plate and the cylinder's walls in the plane: thin blocks whose outside holds the disks.
void write_walls(std::ostream& in, const TestConfig& config, const DeckPlan& plan) {
  const double half_l = 0.5 * config.test.plate_width_m;
  const double half_d = 0.5 * config.test.cylinder_diameter_m;
  const double w = plan.wall_thickness_m, h = plan.fill.wall_height_m;
  write_lift_variables(in, config);
  in << "# walls: finite blocks " << w << " m thick; the disks are outside them (side out)\n"
     << "region plate block " << -half_l << " " << half_l << " " << -w
     << " 0 INF INF side out units box\n"
     << "region cylinder_left block " << -half_d - w << " " << -half_d << " 0 " << h
     << " INF INF side out units box move NULL v_lift NULL\n"
     << "region cylinder_right block " << half_d << " " << half_d + w << " 0 " << h
     << " INF INF side out units box move NULL v_lift NULL\n";
  for (const char* wall : {"plate", "cylinder_left", "cylinder_right"}) {
    in << "fix " << wall << " all wall/gran/region granular ${wall_model} region " << wall << "\n";
  }
}

// The walls in space: the round plate a thin solid disk about the z axis whose outside (above)
// holds the spheres, so that they roll off its rim; the tube the lateral surface of an open
// cylinder whose inside holds them, moving up with v_lift.
void write_walls3(std::ostream& in, const TestConfig& config, const DeckPlan& plan) {
  const double plate_r = 0.5 * config.test.plate_width_m;
  const double tube_r = 0.5 * config.test.cylinder_diameter_m;
  const double w = plan.wall_thickness_m, h = plan.fill.wall_height_m;
  write_lift_variables(in, config);
  in << "# the plate: a disk of radius L/2, " << w
     << " m thick, the spheres outside it (side out)\n"
     << "region plate cylinder z 0 0 " << plate_r << " " << -w << " 0 side out units box\n"
     << "# the tube: radius D/2 from the plate to the wall height, open at both ends, the spheres "
        "inside (side in)\n"
     << "region cylinder cylinder z 0 0 " << tube_r << " 0 " << h
     << " side in open 1 open 2 units box move NULL NULL v_lift\n";
  for (const char* wall : {"plate", "cylinder"}) {
    in << "fix " << wall << " all wall/gran/region granular ${wall_model} region " << wall << "\n";
  }
}

// Integration, neighbours, and what the phases check: the fastest particle and the highest top.
void write_integration(std::ostream& in, const TestConfig& config, const DeckPlan& plan) {
  const bool disk = config.material.mass_model == engine::MassModel::disk;
  const double rho = config.material.density_kg_m3;
  const double r_min = *std::min_element(plan.radii.begin(), plan.radii.end());
  const char* up = plan.space ? "z" : "y";
  in << "fix gravity all gravity " << config.solver.gravity_m_s2
     << (plan.space ? " vector 0 0 -1\n" : " vector 0 -1 0\n") << "fix integrate all nve/sphere"
     << (disk ? " disc" : "") << "\n"
     << (plan.space ? "" : "fix flat all enforce2d\n") << "neighbor " << 0.2 * r_min
     << " bin  # Repose's skin: 0.2 r_min\n"
     << "neigh_modify delay 0 every 1 check yes\ntimestep " << plan.dt_s
     << "  # Repose's time step\n"
     << "variable speed atom sqrt(vx*vx+vy*vy" << (plan.space ? "+vz*vz" : "")
     << ")\ncompute vmax all reduce max v_speed\n"
     << "variable vmax equal c_vmax\n"
     << "# a " << plan.noun() << "'s top, its radius from its mass\nvariable top atom \"" << up
     << "+"
     << (disk ? "sqrt(mass/(PI*" + number(rho * config.material.thickness_m) + "))"
              : "(3*mass/(4*PI*" + number(rho) + "))^(1.0/3.0)")
     << "\"\ncompute top all reduce max v_top\nvariable top_max equal c_top\n"
     << "thermo_style custom step time atoms c_vmax c_top v_lift\n"
     << "thermo_modify lost ignore norm no  # " << plan.noun()
     << "s below -d_max leave the box: deleted\n"
     << "thermo " << 10 * plan.steps_per_check << "\n";
}

// Settle, (trim), lift, rest and the final dump.
void write_phases(std::ostream& in, const TestConfig& config, const DeckPlan& plan) {
  const SolverConfig& s = config.solver;
  const long n = plan.steps_per_check;
  const std::string noun = plan.noun();
  const double lift_limit = s.lift_time_limit_s > 0
                                ? s.lift_time_limit_s
                                : 2 * config.test.cylinder_height_m / config.test.lift_speed_m_s;
  in << "# settle: until the fastest " << noun
     << " is slower than solver.rest_speed (checked every "
        "solver.check_interval), at most solver.settle_time_limit\n"
     << "fix at_rest all halt " << n << " v_vmax < " << s.rest_speed_m_s << " error continue\n"
     << "run " << phase_steps(s.settle_time_limit_s, n, plan.dt_s) << "\nunfix at_rest\n"
     << "print \"settle ended at t = $(time) s\"\n";
  if (plan.fill.trim_after_settle) {
    in << "# dense fill: the disks reaching above the fill height are removed\n"
       << "variable above atom \"v_top > " << plan.fill.fill_height_m << "\"\n"
       << "group above variable above\ndelete_atoms group above\ngroup above delete\n";
  }
  in << "# lift: until the walls' lower ends are a d_max above the highest " << noun
     << " top, at most solver.lift_time_limit\n"
     << "variable lift_start equal $(time)\n"
     << "variable clearance equal \"v_top_max+" << plan.fill.d_max_m << "-v_lift\"\n"
     << "fix cleared all halt " << n << " v_clearance < 0 error continue\n"
     << "run " << phase_steps(lift_limit, n, plan.dt_s) << "\nunfix cleared\n"
     << "variable lift_end equal $(time)\nprint \"lift ended at t = $(time) s\"\n"
     << "# rest: the rest criterion again, at most solver.rest_time_limit\n"
     << "fix at_rest all halt " << n << " v_vmax < " << s.rest_speed_m_s << " error continue\n"
     << "run " << phase_steps(s.rest_time_limit_s, n, plan.dt_s) << "\nunfix at_rest\n"
     << "print \"rest ended at t = $(time) s with $(atoms) " << noun << "s\"\n"
     << "write_dump all custom " << kLammpsDumpFile
     << (plan.space ? " id x y z radius" : " id x y radius") << " modify format float %.17g\n";
}

DeckPlan plan_deck(const TestConfig& config) {
  refuse_unmappable(config);
  check_time_step(config);
  DeckPlan plan;
  plan.space = config.test.dimensions == 3;
  plan.fill = generate_fill(config, config.solver.seed);
  plan.radii = fill_radii(plan.fill);
  if (plan.radii.empty()) {
    throw ConfigError(config.where("test.fill_height") +
                      ": the fill holds no particle, so there is nothing to export");
  }
  try {
    if (plan.space) {
      const engine::WorldDef3 def = aor_world_definition3(config, plan.fill);
      plan.dt_s = engine::checked_time_step(engine::LinearRollingVdw3(def), def);
    } else {
      plan.dt_s = engine::checked_time_step(aor_world_definition(config, plan.fill));
    }
  } catch (const engine::DefinitionError& e) {
    throw ConfigError(config.where("solver.time_step") + ": " + e.what());
  }
  plan.steps_per_check =
      std::max(1L, static_cast<long>(config.solver.check_interval_s / plan.dt_s));
  double r_sum = 0;
  for (double r : plan.radii) r_sum += r;
  plan.r_mean_m = r_sum / static_cast<double>(plan.radii.size());
  plan.wall_thickness_m = 0.01 * *std::min_element(plan.radii.begin(), plan.radii.end());
  const MeanInertia mean = mean_inertia(config, plan.radii);
  if (config.material.contact.law == engine::ContactLawKind::linear) {
    const LammpsGranular pair = contact_model(config, plan.r_mean_m, mean, false);
    const LammpsGranular wall = contact_model(config, plan.r_mean_m, mean, true);
    plan.model_legend = config.material.contact.rolling_damping_ratio > 0
                            ? "# hooke kn eta_n0 | linear_history kt (= ks) xgammat mu | sds "
                              "k_roll (= ks) gamma_roll mu_r\n"
                            : "# hooke kn eta_n0 | linear_history kt (= ks) xgammat mu | sds "
                              "k_roll (= ks) 0 mu_r\n";
    plan.pair_model = granular_arguments(pair);
    plan.wall_model = granular_arguments(wall);
    plan.warnings = approximations(config, pair, wall);
    const engine::ContactModelDef& c = config.material.contact;
    if (plan.space && (c.wall_rolling_resistance > 0 || c.rolling_damping_ratio > 0)) {
      // fix wall/gran's Reff on the inside of a cylinder of radius R is R_w r / (R_w + r) with
      // R_w = -2R (FixWallGran::granular, region_cylinder.cpp): the rolling lever and the SDS
      // limit of a sphere on the tube are that, where Repose's are r (a wall's Rbar).
      const double tube_r = 0.5 * config.test.cylinder_diameter_m;
      const double lever = 2 * tube_r * plan.r_mean_m / (2 * tube_r - plan.r_mean_m);
      plan.warnings.push_back(
          "test.cylinder_diameter: LAMMPS's rolling lever of a sphere on the inside of the tube is "
          "Reff = 2R r / (2R - r), " +
          number(100 * (lever / plan.r_mean_m - 1)) +
          " % above Repose's r for the mean sphere (the plate's face is r in both)");
    }
  } else {
    const LammpsHertzMindlin pair =
        lammps_hertz_mindlin(config, plan.r_mean_m, mean.mass_kg, false);
    const LammpsHertzMindlin wall = lammps_hertz_mindlin(config, plan.r_mean_m, mean.mass_kg, true);
    plan.model_legend = hertz_mindlin_legend(pair, wall);
    plan.pair_model = hertz_mindlin_arguments(pair);
    plan.wall_model = hertz_mindlin_arguments(wall);
    plan.warnings = hertz_mindlin_approximations(config, pair, wall);
  }
  return plan;
}

}  // namespace

LammpsDeck lammps_aor_deck(const TestConfig& config) {
  const DeckPlan plan = plan_deck(config);
  LammpsDeck deck;
  deck.particles = plan.radii.size();
  deck.time_step_s = plan.dt_s;
  deck.warnings = plan.warnings;
  const double half_l = 0.5 * config.test.plate_width_m, h = plan.fill.wall_height_m;
  const std::string title = "Repose AOR test of " + config.source + ", seed " +
                            std::to_string(config.solver.seed) + ": the fill before the settle";
  if (plan.space) {
    // Spheres that roll off the plate fall below -d_max and leave the box, as Repose deletes them.
    const double reach = half_l + h;
    deck.data = lammps_data_file(
        title, plan.fill.spheres, config.material.density_kg_m3,
        {-reach, reach, -reach, reach, -plan.fill.d_max_m, 3 * h + config.test.plate_width_m});
  } else {
    deck.data = lammps_data_file(
        title, plan.fill.disks, config.material.density_kg_m3,
        {-half_l - h, half_l + h, -plan.fill.d_max_m, 3 * h + config.test.plate_width_m});
  }
  std::ostringstream in;
  in.precision(10);
  in << "# LAMMPS deck of Repose's AOR test: " << config.source << ", seed " << config.solver.seed
     << ", " << deck.particles << " " << plan.noun()
     << "s (written by repose export lammps; docs/validation.md)\n";
  for (const std::string& w : deck.warnings) in << "# approximate: " << w << "\n";
  write_model(in, config, plan);
  if (plan.space) {
    write_walls3(in, config, plan);
  } else {
    write_walls(in, config, plan);
  }
  write_integration(in, config, plan);
  write_phases(in, config, plan);
  deck.input = in.str();
  return deck;
}

}  // namespace repose::study
