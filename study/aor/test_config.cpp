// Parsing and validation of test configurations (see test_config.hpp).
#include "study/aor/test_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "study/common/nearest_name.hpp"
#include "study/common/number_text.hpp"
#include "study/common/toml_file.hpp"

namespace repose::study {

namespace {

// A key's setter receives the TOML node and throws std::invalid_argument with a message if the
// value is of the wrong type or out of the key's own range.
using Setter = std::function<void(TestConfig&, const toml::node&)>;
using Getter = std::function<std::string(const TestConfig&)>;

struct KeySpec {
  std::string key;   // "section.name"
  std::string unit;  // "m", "Pa", "-", ...
  std::string doc;
  Setter set;
  Getter get;
  // Whether to_toml writes the key: keys of an alternative input form (the direct stiffnesses)
  // are written only when that form is in use, so that a configuration's text, and the
  // fingerprints hashed from it, are those of the form it uses. Empty: always.
  std::function<bool(const TestConfig&)> written = {};
};

// A configuration value as TOML float text, to six significant digits (`repose keys`, the
// configuration echo). Values are finite (number() refuses the others).
std::string six_digit_toml_float(double v) {
  return as_toml_float(significant_digits_text(v, 6));
}

double as_number(const toml::node& node) {
  if (auto v = node.value<double>()) return *v;  // integers convert too
  throw std::invalid_argument("must be a number");
}

std::string as_string(const toml::node& node) {
  if (auto v = node.value<std::string>()) return *v;
  throw std::invalid_argument("must be a string");
}

KeySpec number(std::string key, std::string unit, std::string doc,
               std::function<double&(TestConfig&)> field) {
  return {std::move(key), std::move(unit), std::move(doc),
          [field](TestConfig& c, const toml::node& n) {
            const double v = as_number(n);
            if (!std::isfinite(v)) throw std::invalid_argument("must be finite");
            field(c) = v;
          },
          [field](const TestConfig& c) {
            TestConfig copy = c;
            return six_digit_toml_float(field(copy));
          }};
}

bool uses_direct_stiffness(const TestConfig& c) {
  return c.material.contact.stiffness_input == engine::StiffnessInput::direct;
}

// A direct spring stiffness (N/m, LIGGGHTS hooke/stiffness): setting it selects the direct input,
// and the modulus keys are then not written (validate refuses a file that gives both forms).
KeySpec direct_stiffness(std::string key, std::string doc,
                         std::function<double&(TestConfig&)> field) {
  KeySpec spec = number(std::move(key), "N/m", std::move(doc), field);
  spec.set = [inner = spec.set](TestConfig& c, const toml::node& n) {
    inner(c, n);
    c.material.contact.stiffness_input = engine::StiffnessInput::direct;
  };
  spec.written = uses_direct_stiffness;
  return spec;
}

// A key of the modulus form of the stiffness (the default), not written under the direct form.
KeySpec modulus_form(KeySpec spec) {
  spec.written = [key = spec.key](const TestConfig& c) {
    return !uses_direct_stiffness(c) &&
           (c.material.contact.law != engine::ContactLawKind::hertz_mindlin ||
            c.origin.count(key) > 0);
  };
  return spec;
}

bool uses_hertz_mindlin(const TestConfig& c) {
  return c.material.contact.law == engine::ContactLawKind::hertz_mindlin;
}

// A key of the linear law's springs and dashpots: not read under Hertz-Mindlin, and written there
// only when given (a base configuration that a design's level switches to the linear law).
KeySpec linear_law_key(KeySpec spec) {
  spec.written = [inner = spec.written, key = spec.key](const TestConfig& c) {
    return (!uses_hertz_mindlin(c) || c.origin.count(key) > 0) && (!inner || inner(c));
  };
  return spec;
}

// The Hertz-Mindlin keys, written when the law is chosen or any of its keys is given (a base
// configuration that a design's level switches to it), so that the text of a linear-law
// configuration, and its fingerprints, are what they were before the law existed.
const std::vector<std::string>& hertz_mindlin_keys() {
  static const std::vector<std::string> keys = {
      "material.contact_law",         "material.youngs_modulus",
      "material.poisson_ratio",       "material.restitution",
      "material.wall_youngs_modulus", "material.wall_poisson_ratio",
      "material.wall_restitution",    "material.impact_speed",
      "material.rolling_model",       "material.cohesion_model",
      "material.work_of_adhesion",    "material.cohesion_energy_density"};
  return keys;
}

bool writes_hertz_mindlin(const TestConfig& c) {
  if (uses_hertz_mindlin(c)) return true;
  return std::any_of(hertz_mindlin_keys().begin(), hertz_mindlin_keys().end(),
                     [&c](const std::string& key) { return c.origin.count(key) > 0; });
}

KeySpec hertz_mindlin_key(KeySpec spec) {
  spec.written = writes_hertz_mindlin;
  return spec;
}

// A Hertz-Mindlin wall constant that defaults to the particles' value (unset: as the particles).
KeySpec wall_counterpart(std::string key, std::string unit, std::string doc,
                         std::function<std::optional<double>&(TestConfig&)> field,
                         std::function<double(const engine::HertzMindlinDef&)> resolved) {
  return hertz_mindlin_key({std::move(key), std::move(unit), std::move(doc),
                            [field](TestConfig& c, const toml::node& n) {
                              const double v = as_number(n);
                              if (!std::isfinite(v)) throw std::invalid_argument("must be finite");
                              field(c) = v;
                            },
                            [resolved](const TestConfig& c) {
                              return six_digit_toml_float(
                                  resolved(c.material.contact.hertz_mindlin));
                            }});
}

// A key of the porosity fill, written only when test.fill = "porosity", so that the text of a
// dense-fill configuration, and its fingerprints, are what they were before the key existed.
KeySpec porosity_fill_key(KeySpec spec) {
  spec.written = [](const TestConfig& c) { return c.test.fill == FillMethod::porosity; };
  return spec;
}

// Whether a configuration is of a shear test: any [shear] key given or changed. Only then are the
// [shear] keys written, so that an AOR configuration's text, and its fingerprints, are what they
// were before the shear test existed.
bool uses_shear(const TestConfig& c) {
  if (!(c.shear == ShearConfig{})) return true;
  return std::any_of(c.origin.begin(), c.origin.end(),
                     [](const auto& o) { return o.first.rfind("shear.", 0) == 0; });
}

KeySpec shear_key(KeySpec spec) {
  spec.written = uses_shear;
  return spec;
}

KeySpec shear_number(std::string key, std::string unit, std::string doc,
                     std::function<double&(TestConfig&)> field) {
  return shear_key(number(std::move(key), std::move(unit), std::move(doc), std::move(field)));
}

// shear.normal_stresses: an array of numbers (Pa).
KeySpec normal_stresses_key() {
  return shear_key({"shear.normal_stresses", "Pa",
                    "normal stresses of the test, one shear each (Figure 6)",
                    [](TestConfig& c, const toml::node& n) {
                      const toml::array* values = n.as_array();
                      if (!values)
                        throw std::invalid_argument("must be an array of numbers, e.g. [1e5, 2e5]");
                      c.shear.normal_stresses_pa.clear();
                      for (const toml::node& v : *values) {
                        const double x = as_number(v);
                        if (!std::isfinite(x))
                          throw std::invalid_argument("must hold finite numbers");
                        c.shear.normal_stresses_pa.push_back(x);
                      }
                    },
                    [](const TestConfig& c) {
                      std::string out = "[";
                      for (std::size_t i = 0; i < c.shear.normal_stresses_pa.size(); ++i) {
                        if (i > 0)
                          out += ", ";  // appended piece by piece: GCC 12's -Wstringop-overflow
                        out += six_digit_toml_float(c.shear.normal_stresses_pa[i]);
                      }
                      return out + "]";
                    }});
}

template <class Enum>
KeySpec choice(std::string key, std::string doc, std::vector<std::pair<std::string, Enum>> options,
               std::function<Enum&(TestConfig&)> field,
               std::function<void(TestConfig&)> also = {}) {
  return {std::move(key), "-", std::move(doc),
          [options, field, also](TestConfig& c, const toml::node& n) {
            const std::string s = as_string(n);
            for (const auto& [name, value] : options) {
              if (name == s) {
                field(c) = value;
                if (also) also(c);
                return;
              }
            }
            std::string list;
            for (const auto& o : options) list += (list.empty() ? "" : ", ") + o.first;
            throw std::invalid_argument("must be one of " + list + ", got \"" + s + "\"");
          },
          [options, field](const TestConfig& c) {
            for (const auto& [name, value] : options) {
              TestConfig copy = c;
              if (value == field(copy)) return "\"" + name + "\"";
            }
            return std::string("?");
          }};
}

const std::vector<KeySpec>& key_table() {
  using engine::MassModel;
  static const std::vector<KeySpec> table = {
      // [material]: the paper's Table 5 where it gives a value.
      number("material.density", "kg/m^3", "particle density (Table 5)",
             [](TestConfig& c) -> double& { return c.material.density_kg_m3; }),
      hertz_mindlin_key(choice<engine::ContactLawKind>(
          "material.contact_law",
          "\"linear\" (the paper's: linear springs, rrlinear, Hamaker) or \"hertz_mindlin\" "
          "(EDEM's and LIGGGHTS's default; needs mass_model = \"sphere\")",
          {{"linear", engine::ContactLawKind::linear},
           {"hertz_mindlin", engine::ContactLawKind::hertz_mindlin}},
          [](TestConfig& c) -> engine::ContactLawKind& { return c.material.contact.law; })),
      hertz_mindlin_key(number("material.youngs_modulus", "Pa",
                               "E of the particles (hertz_mindlin)",
                               [](TestConfig& c) -> double& {
                                 return c.material.contact.hertz_mindlin.youngs_modulus_pa;
                               })),
      hertz_mindlin_key(number(
          "material.poisson_ratio", "-", "nu of the particles (hertz_mindlin)",
          [](TestConfig& c) -> double& { return c.material.contact.hertz_mindlin.poisson_ratio; })),
      hertz_mindlin_key(number(
          "material.restitution", "-", "restitution of a particle-particle impact (hertz_mindlin)",
          [](TestConfig& c) -> double& { return c.material.contact.hertz_mindlin.restitution; })),
      wall_counterpart(
          "material.wall_youngs_modulus", "Pa",
          "E of the walls (hertz_mindlin; default: as the particles)",
          [](TestConfig& c) -> std::optional<double>& {
            return c.material.contact.hertz_mindlin.wall_youngs_modulus_pa;
          },
          [](const engine::HertzMindlinDef& h) { return h.wall_youngs_modulus(); }),
      wall_counterpart(
          "material.wall_poisson_ratio", "-",
          "nu of the walls (hertz_mindlin; default: as the particles)",
          [](TestConfig& c) -> std::optional<double>& {
            return c.material.contact.hertz_mindlin.wall_poisson_ratio;
          },
          [](const engine::HertzMindlinDef& h) { return h.wall_poisson(); }),
      wall_counterpart(
          "material.wall_restitution", "-",
          "restitution of a particle-wall impact (hertz_mindlin; default: restitution)",
          [](TestConfig& c) -> std::optional<double>& {
            return c.material.contact.hertz_mindlin.wall_restitution;
          },
          [](const engine::HertzMindlinDef& h) { return h.wall_restitution_or_default(); }),
      hertz_mindlin_key(number(
          "material.impact_speed", "m/s",
          "fastest expected impact: sizes the time step and the contact duration (hertz_mindlin)",
          [](TestConfig& c) -> double& {
            return c.material.contact.hertz_mindlin.impact_speed_m_s;
          })),
      hertz_mindlin_key(choice<engine::RollingModel>(
          "material.rolling_model",
          "rolling resistance under hertz_mindlin: \"rrlinear\" (eqs. 9-16), \"epsd\", \"epsd2\" "
          "(LIGGGHTS) or \"cdt\" (constant torque, EDEM type A)",
          {{"rrlinear", engine::RollingModel::rrlinear},
           {"epsd", engine::RollingModel::epsd},
           {"epsd2", engine::RollingModel::epsd2},
           {"cdt", engine::RollingModel::cdt}},
          [](TestConfig& c) -> engine::RollingModel& {
            return c.material.contact.hertz_mindlin.rolling_model;
          })),
      hertz_mindlin_key(choice<engine::CohesionModel>(
          "material.cohesion_model",
          "adhesion under hertz_mindlin: \"hamaker\" (van der Waals, material.hamaker), \"jkr\" "
          "(work_of_adhesion) or \"sjkr\" (cohesion_energy_density)",
          {{"hamaker", engine::CohesionModel::hamaker},
           {"jkr", engine::CohesionModel::jkr},
           {"sjkr", engine::CohesionModel::sjkr}},
          [](TestConfig& c) -> engine::CohesionModel& {
            return c.material.contact.hertz_mindlin.cohesion_model;
          })),
      hertz_mindlin_key(number("material.work_of_adhesion", "J/m^2",
                               "JKR's w (2 x the surface energy): pull-off 3/2 pi w R* (jkr)",
                               [](TestConfig& c) -> double& {
                                 return c.material.contact.hertz_mindlin.work_of_adhesion_j_m2;
                               })),
      hertz_mindlin_key(
          number("material.cohesion_energy_density", "J/m^3",
                 "k of the simplified JKR: attraction k x contact area (sjkr)",
                 [](TestConfig& c) -> double& {
                   return c.material.contact.hertz_mindlin.cohesion_energy_density_j_m3;
                 })),
      modulus_form(
          number("material.effective_modulus", "Pa", "E*, kn = A E*/L (PFC deformability; Table 5)",
                 [](TestConfig& c) -> double& { return c.material.contact.effective_modulus_pa; })),
      modulus_form(
          number("material.stiffness_ratio", "-", "kappa = kn/ks (Table 5)",
                 [](TestConfig& c) -> double& { return c.material.contact.stiffness_ratio; })),
      direct_stiffness(
          "material.normal_stiffness", "kn of every contact, instead of the modulus",
          [](TestConfig& c) -> double& { return c.material.contact.normal_stiffness_n_per_m; }),
      direct_stiffness(
          "material.shear_stiffness", "ks of every contact, with normal_stiffness",
          [](TestConfig& c) -> double& { return c.material.contact.shear_stiffness_n_per_m; }),
      number("material.friction", "-", "sliding friction, particle-particle (Table 5)",
             [](TestConfig& c) -> double& { return c.material.contact.friction; }),
      number("material.wall_friction", "-", "sliding friction, particle-wall (Table 5)",
             [](TestConfig& c) -> double& { return c.material.contact.wall_friction; }),
      number("material.rolling_resistance", "-", "mu_r, particle-particle (eq. 13; Table 5)",
             [](TestConfig& c) -> double& { return c.material.contact.rolling_resistance; }),
      number("material.wall_rolling_resistance", "-", "mu_r, particle-wall",
             [](TestConfig& c) -> double& { return c.material.contact.wall_rolling_resistance; }),
      linear_law_key(
          number("material.normal_damping", "-", "normal critical damping ratio beta_n (assumed)",
                 [](TestConfig& c) -> double& { return c.material.contact.normal_damping_ratio; })),
      linear_law_key(
          number("material.shear_damping", "-", "shear critical damping ratio beta_s",
                 [](TestConfig& c) -> double& { return c.material.contact.shear_damping_ratio; })),
      number("material.rolling_damping", "-", "rolling viscous damping ratio eta_r (eq. 14)",
             [](TestConfig& c) -> double& { return c.material.contact.rolling_damping_ratio; }),
      number("material.hamaker", "J", "Hamaker constant Q (assumed: the paper gives none)",
             [](TestConfig& c) -> double& { return c.material.contact.hamaker_j; }),
      number("material.min_separation", "m", "Z0, van der Waals gap floor (assumed)",
             [](TestConfig& c) -> double& { return c.material.contact.min_separation_m; }),
      number("material.vdw_cutoff", "m", "gap beyond which van der Waals is zero (assumed)",
             [](TestConfig& c) -> double& { return c.material.contact.vdw_cutoff_m; }),
      choice<MassModel>("material.mass_model",
                        "\"disk\" (m = rho pi R^2 t, as PFC2D) or \"sphere\" (m = 4/3 pi R^3 rho)",
                        {{"disk", MassModel::disk}, {"sphere", MassModel::sphere}},
                        [](TestConfig& c) -> MassModel& { return c.material.mass_model; }),
      number("material.thickness", "m", "disk thickness t (disk mass model, and A = 2 r t)",
             [](TestConfig& c) -> double& { return c.material.thickness_m; }),
      number("material.local_damping", "-", "Cundall local damping alpha (0 = off)",
             [](TestConfig& c) -> double& { return c.material.damping.local; }),
      number("material.global_damping", "1/s", "global viscous damping rate of eq. 3 (0 = off)",
             [](TestConfig& c) -> double& { return c.material.damping.global_rate_per_s; }),
      // [psd]
      choice<PsdKind>("psd.kind", "uniform | gaussian | lognormal | rosin_rammler | table",
                      {{"uniform", PsdKind::uniform},
                       {"gaussian", PsdKind::gaussian},
                       {"lognormal", PsdKind::lognormal},
                       {"rosin_rammler", PsdKind::rosin_rammler},
                       {"table", PsdKind::table}},
                      [](TestConfig& c) -> PsdKind& { return c.psd.kind; }),
      choice<PsdBasis>(
          "psd.basis", "\"number\" or \"volume\" (default: volume for table and rosin_rammler)",
          {{"number", PsdBasis::number}, {"volume", PsdBasis::volume}},
          [](TestConfig& c) -> PsdBasis& { return c.psd.basis; },
          [](TestConfig& c) { c.psd.basis_given = true; }),
      number("psd.min", "m", "smallest diameter",
             [](TestConfig& c) -> double& { return c.psd.min_m; }),
      number("psd.max", "m", "largest diameter",
             [](TestConfig& c) -> double& { return c.psd.max_m; }),
      number("psd.mean", "m", "gaussian mean (0: centre of [min, max])",
             [](TestConfig& c) -> double& { return c.psd.mean_m; }),
      number("psd.sigma", "m", "gaussian sigma (0: (max - min) / 6)",
             [](TestConfig& c) -> double& { return c.psd.sigma_m; }),
      number("psd.median", "m", "lognormal median (0: sqrt(min max))",
             [](TestConfig& c) -> double& { return c.psd.median_m; }),
      number("psd.geometric_sd", "-", "lognormal geometric standard deviation (0: 1.5)",
             [](TestConfig& c) -> double& { return c.psd.geometric_sd; }),
      number("psd.d63", "m", "Rosin-Rammler size parameter (0: centre of [min, max])",
             [](TestConfig& c) -> double& { return c.psd.d63_m; }),
      number("psd.spread", "-", "Rosin-Rammler spread n (0: 3)",
             [](TestConfig& c) -> double& { return c.psd.spread; }),
      {"psd.table", "m, %",
       "measured curve: [[diameter_m, cumulative_percent], ...] (kind = \"table\")",
       [](TestConfig& c, const toml::node& n) {
         const toml::array* rows = n.as_array();
         if (!rows) throw std::invalid_argument("must be an array of [diameter_m, percent] pairs");
         c.psd.table_diameter_m.clear();
         c.psd.table_cumulative_percent.clear();
         for (const toml::node& row : *rows) {
           const toml::array* pair = row.as_array();
           if (!pair || pair->size() != 2) {
             throw std::invalid_argument("each row must be [diameter_m, cumulative_percent]");
           }
           c.psd.table_diameter_m.push_back(as_number(*pair->get(0)));
           c.psd.table_cumulative_percent.push_back(as_number(*pair->get(1)));
         }
       },
       [](const TestConfig& c) {
         std::string out = "[";
         for (std::size_t i = 0; i < c.psd.table_diameter_m.size(); ++i) {
           out += (i ? ", [" : "[") + six_digit_toml_float(c.psd.table_diameter_m[i]) + ", " +
                  six_digit_toml_float(c.psd.table_cumulative_percent[i]) + "]";
         }
         return out + "]";
       }},
      // [test]: the paper's Figure 9.
      number("test.cylinder_diameter", "m", "D, inner diameter of the lifted cylinder",
             [](TestConfig& c) -> double& { return c.test.cylinder_diameter_m; }),
      number("test.cylinder_height", "m", "H",
             [](TestConfig& c) -> double& { return c.test.cylinder_height_m; }),
      number("test.plate_width", "m", "L, width of the base plate",
             [](TestConfig& c) -> double& { return c.test.plate_width_m; }),
      number("test.lift_speed", "m/s", "V",
             [](TestConfig& c) -> double& { return c.test.lift_speed_m_s; }),
      number("test.fill_height", "m", "height the cylinder is filled to (0: H)",
             [](TestConfig& c) -> double& { return c.test.fill_height_m; }),
      porosity_fill_key(choice<FillMethod>(
          "test.fill",
          "\"dense\" (drop and roll, trimmed) or \"porosity\" (test.porosity, not trimmed)",
          {{"dense", FillMethod::dense}, {"porosity", FillMethod::porosity}},
          [](TestConfig& c) -> FillMethod& { return c.test.fill; })),
      porosity_fill_key(number("test.porosity", "-",
                               "2D porosity of the generated fill, fill = \"porosity\" (Table 5)",
                               [](TestConfig& c) -> double& { return c.test.porosity; })),
      // [solver]
      number("solver.time_step", "s", "0: time_step_safety x stability limit sqrt(m/k)",
             [](TestConfig& c) -> double& { return c.solver.time_step_s; }),
      number("solver.time_step_safety", "-", "fraction of the stability limit",
             [](TestConfig& c) -> double& { return c.solver.time_step_safety; }),
      number("solver.min_steps_per_contact", "-",
             "refuse a time step resolving the shortest contact by fewer steps",
             [](TestConfig& c) -> double& { return c.solver.min_steps_per_contact; }),
      number("solver.blowup_speed", "m/s",
             "a particle faster than this is a numerical blow-up (0: 10 x free fall from the "
             "cylinder top)",
             [](TestConfig& c) -> double& { return c.solver.blowup_speed_m_s; }),
      number("solver.gravity", "m/s^2", "gravitational acceleration",
             [](TestConfig& c) -> double& { return c.solver.gravity_m_s2; }),
      number("solver.rest_speed", "m/s", "at rest when the fastest particle is slower",
             [](TestConfig& c) -> double& { return c.solver.rest_speed_m_s; }),
      number("solver.settle_time_limit", "s", "longest settle before the lift",
             [](TestConfig& c) -> double& { return c.solver.settle_time_limit_s; }),
      number("solver.rest_time_limit", "s", "longest wait for rest after the lift",
             [](TestConfig& c) -> double& { return c.solver.rest_time_limit_s; }),
      number("solver.lift_time_limit", "s", "longest lift (0: 2 H / V)",
             [](TestConfig& c) -> double& { return c.solver.lift_time_limit_s; }),
      number("solver.check_interval", "s", "simulated time between rest checks and progress",
             [](TestConfig& c) -> double& { return c.solver.check_interval_s; }),
      {"solver.seed", "-", "random seed of the size sampling and placement (--seed overrides)",
       [](TestConfig& c, const toml::node& n) {
         const auto v = n.value<std::int64_t>();
         if (!v || *v < 0) throw std::invalid_argument("must be a non-negative integer");
         c.solver.seed = static_cast<unsigned long>(*v);
       },
       [](const TestConfig& c) { return std::to_string(c.solver.seed); }},
      // [measure]
      number("measure.column_width", "m", "contour column width (0: 2 d_max)",
             [](TestConfig& c) -> double& { return c.measure.column_width_m; }),
      number("measure.fit_low", "-", "flank fit from this fraction of the heap height",
             [](TestConfig& c) -> double& { return c.measure.fit_low; }),
      number("measure.fit_high", "-", "flank fit up to this fraction of the heap height",
             [](TestConfig& c) -> double& { return c.measure.fit_high; }),
      // [shear]: the virtual direct shear test (docs/shear.md), written only when used.
      shear_number("shear.box_width", "m", "W, inner width of the box (0: 30 psd.max)",
                   [](TestConfig& c) -> double& { return c.shear.box_width_m; }),
      shear_number("shear.box_height", "m",
                   "H, height of the sample, both halves (shear plane at H/2; 0: 12 psd.max)",
                   [](TestConfig& c) -> double& { return c.shear.box_height_m; }),
      shear_number("shear.shear_speed", "m/s",
                   "speed of the lower half (0: inertial number 5e-4 at the lowest stress)",
                   [](TestConfig& c) -> double& { return c.shear.shear_speed_m_s; }),
      shear_number("shear.shear_displacement", "m", "how far the lower half moves (0: 0.15 W)",
                   [](TestConfig& c) -> double& { return c.shear.shear_displacement_m; }),
      normal_stresses_key(),
      shear_number("shear.servo_gain", "m/s/Pa",
                   "lid speed per stress error (0: automatic, docs/shear.md)",
                   [](TestConfig& c) -> double& { return c.shear.servo_gain_m_s_per_pa; }),
      shear_number("shear.servo_max_speed", "m/s", "lid speed limit (0: 10 x shear_speed)",
                   [](TestConfig& c) -> double& { return c.shear.servo_max_speed_m_s; }),
      shear_number("shear.consolidation_time_limit", "s", "longest consolidation under the lid",
                   [](TestConfig& c) -> double& { return c.shear.consolidation_time_limit_s; }),
      shear_number("shear.sample_count", "-", "samples of each shear curve (an integer >= 10)",
                   [](TestConfig& c) -> double& { return c.shear.sample_count; }),
      shear_number("shear.residual_fraction", "-",
                   "residual stress: mean over this last fraction of the displacement",
                   [](TestConfig& c) -> double& { return c.shear.residual_fraction; }),
  };
  return table;
}

const KeySpec* find_key(const std::string& key) {
  for (const KeySpec& spec : key_table()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

std::string unknown_key_message(const std::string& key) {
  std::string message = "unknown key '" + key + "'";
  if (const std::optional<std::string> best = nearest_name(key, known_keys())) {
    message += " (did you mean '" + *best + "'?)";
  }
  return message;
}

void set_key(TestConfig& config, const std::string& key, const toml::node& node,
             const std::string& origin) {
  const KeySpec* spec = find_key(key);
  if (!spec) throw ConfigError(origin + ": " + unknown_key_message(key));
  try {
    spec->set(config, node);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(origin + ": " + key + " " + e.what());
  }
  config.origin[key] = origin;
}

}  // namespace

std::string TestConfig::where(const std::string& key) const {
  const auto it = origin.find(key);
  if (it == origin.end()) return key + " (default)";
  return it->second + ": " + key;
}

std::vector<std::string> known_keys() {
  std::vector<std::string> keys;
  for (const KeySpec& spec : key_table()) keys.push_back(spec.key);
  return keys;
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + text + ": expected key=value, for example psd.kind=gaussian");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void apply_key(TestConfig& config, const std::string& key, const std::string& toml_value,
               const std::string& origin) {
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + toml_value);
  } catch (const toml::parse_error&) {
    // A bare word (psd.kind=gaussian) is a string.
    toml::table t;
    t.insert("value", toml_value);
    parsed = std::move(t);
  }
  set_key(config, key, *parsed.get("value"), origin);
}

namespace {

void apply_overrides(TestConfig& config, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) apply_key(config, o.key, o.value, "--set " + o.key);
}

void read_table(TestConfig& config, const toml::table& root, const std::string& path) {
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    const std::string at = path + ":" + std::to_string(section_node.source().begin.line);
    const toml::table* section_table = section_node.as_table();
    if (!section_table) {
      throw ConfigError(
          at + ": " + unknown_key_message(section) +
          "; keys belong to [material], [psd], [test], [solver], [measure] or [shear]");
    }
    for (const auto& [key, node] : *section_table) {
      const std::string full = section + "." + std::string(key.str());
      set_key(config, full, node, path + ":" + std::to_string(node.source().begin.line));
    }
  }
}

}  // namespace

TestConfig default_test_config(const std::vector<Override>& overrides) {
  TestConfig config;
  apply_overrides(config, overrides);
  validate(config);
  return config;
}

TestConfig load_test_config(const std::string& path, const std::vector<Override>& overrides) {
  TestConfig config;
  config.source = path;
  const toml::table root = parse_toml_file(path);
  read_table(config, root, path);
  apply_overrides(config, overrides);
  validate(config);
  return config;
}

namespace {

// "20 m": a value as messages show it, with its unit.
std::string quantity(double value, const std::string& unit) {
  return significant_digits_text(value, 6) + (unit == "-" ? "" : " " + unit);
}

// A length far above a powder test's (above 10 cm): probably given in um or mm, not metres.
std::string metres_hint(double length_m) {
  if (!(length_m > 0.1)) return "";
  const std::string v = significant_digits_text(length_m, 6);
  return "; lengths are in metres (" + v + " um is " + v + "e-6, " + v + " mm is " + v + "e-3)";
}

// The stiffness in one of its two forms: the modulus (effective_modulus, stiffness_ratio) or the
// direct springs (normal_stiffness and shear_stiffness, both).
void check_stiffness_form(const TestConfig& c,
                          const std::function<void(const std::string&, const std::string&)>& fail) {
  const auto given = [&c](const char* key) { return c.origin.count(key) > 0; };
  const bool kn = given("material.normal_stiffness"), ks = given("material.shear_stiffness");
  if (!kn && !ks) return;
  const std::string direct = kn ? "material.normal_stiffness" : "material.shear_stiffness";
  for (const char* modulus_key : {"material.effective_modulus", "material.stiffness_ratio"}) {
    if (given(modulus_key)) {
      fail(direct, "and " + c.where(modulus_key) +
                       " are both given: the stiffness is either the modulus form "
                       "(effective_modulus, stiffness_ratio) or the direct form "
                       "(normal_stiffness, shear_stiffness); remove one");
    }
  }
  if (!kn || !ks) {
    fail(direct, std::string("needs ") +
                     (kn ? "material.shear_stiffness" : "material.normal_stiffness") +
                     " too (the direct stiffness form gives both springs, in N/m)");
  }
}

// Sizes against each other and against the cylinder, with the values and a hint at units.
void check_sizes(const TestConfig& c,
                 const std::function<void(const std::string&, const std::string&)>& fail) {
  const double d_min = c.psd.min_m, d_max = c.psd.max_m;
  if (d_min > 0 && !(d_max > d_min)) {
    const bool min_off = d_min > 0.1 && !(d_max > 0.1);
    fail(min_off ? "psd.min" : "psd.max",
         "= " + quantity(min_off ? d_min : d_max, "m") + " must be " +
             (min_off ? "smaller than psd.max = " + quantity(d_max, "m")
                      : "larger than psd.min = " + quantity(d_min, "m")) +
             metres_hint(min_off ? d_min : d_max));
  }
  try {
    c.psd.validate();
  } catch (const std::invalid_argument& e) {
    const std::string text = e.what();
    const auto space = text.find(' ');
    fail(text.substr(0, space), text.substr(space + 1));
  }
  if (d_max >= c.test.cylinder_diameter_m) {
    fail("psd.max", "= " + quantity(d_max, "m") +
                        " must be smaller than the cylinder diameter (test.cylinder_diameter = " +
                        quantity(c.test.cylinder_diameter_m, "m") + ")" + metres_hint(d_max));
  }
}

// The [shear] keys: lengths and speeds non-negative (0: derived), the box a few d_max across and
// high, the displacement within the lips, at least two distinct positive normal stresses.
void check_shear(const TestConfig& c,
                 const std::function<void(const std::string&, const std::string&)>& fail) {
  const ShearConfig& s = c.shear;
  const auto non_negative = [&](const std::string& key, double v, const char* unit) {
    if (v < 0) fail(key, "must not be negative, got " + quantity(v, unit));
  };
  non_negative("shear.box_width", s.box_width_m, "m");
  non_negative("shear.box_height", s.box_height_m, "m");
  non_negative("shear.shear_speed", s.shear_speed_m_s, "m/s");
  non_negative("shear.shear_displacement", s.shear_displacement_m, "m");
  non_negative("shear.servo_gain", s.servo_gain_m_s_per_pa, "m/s/Pa");
  non_negative("shear.servo_max_speed", s.servo_max_speed_m_s, "m/s");
  const double d_max = c.psd.max_m;
  const double width = s.resolved_box_width_m(d_max), height = s.resolved_box_height_m(d_max);
  if (width < 5 * d_max) {
    fail("shear.box_width", "= " + quantity(width, "m") + " must be at least 5 psd.max (" +
                                quantity(5 * d_max, "m") + ")" + metres_hint(width));
  }
  if (height < 4 * d_max) {
    fail("shear.box_height", "= " + quantity(height, "m") + " must be at least 4 psd.max (" +
                                 quantity(4 * d_max, "m") + ", two diameters a half)" +
                                 metres_hint(height));
  }
  if (s.resolved_shear_displacement_m(d_max) > 0.5 * width) {
    fail("shear.shear_displacement", "= " + quantity(s.resolved_shear_displacement_m(d_max), "m") +
                                         " must not exceed half the box width (" +
                                         quantity(0.5 * width, "m") + ")");
  }
  if (s.normal_stresses_pa.size() < 2) {
    fail("shear.normal_stresses", "must hold at least two stresses (a line is fitted to them)");
  }
  for (double sigma : s.normal_stresses_pa) {
    if (!(sigma > 0))
      fail("shear.normal_stresses", "must be positive, got " + quantity(sigma, "Pa"));
  }
  if (std::adjacent_find(s.normal_stresses_pa.begin(), s.normal_stresses_pa.end(),
                         [](double a, double b) { return !(b > a); }) !=
      s.normal_stresses_pa.end()) {
    fail("shear.normal_stresses", "must be increasing (each stress once)");
  }
  if (!(s.consolidation_time_limit_s > 0)) {
    fail("shear.consolidation_time_limit",
         "must be positive, got " + quantity(s.consolidation_time_limit_s, "s"));
  }
  if (!(s.sample_count >= 10 && s.sample_count <= 1e6 &&
        std::floor(s.sample_count) == s.sample_count)) {
    fail("shear.sample_count",
         "must be an integer from 10 to 1e6, got " + quantity(s.sample_count, "-"));
  }
  if (!(s.residual_fraction > 0 && s.residual_fraction < 1)) {
    fail("shear.residual_fraction", "must be in (0, 1), got " + quantity(s.residual_fraction, "-"));
  }
}

}  // namespace

void validate(const TestConfig& c) {
  const std::function<void(const std::string&, const std::string&)> fail =
      [&c](const std::string& key, const std::string& message) {
        throw ConfigError(c.where(key) + " " + message);
      };
  auto positive = [&](const std::string& key, double v, const char* unit) {
    if (!(v > 0)) fail(key, "must be positive, got " + quantity(v, unit));
  };
  auto non_negative = [&](const std::string& key, double v, const char* unit) {
    if (v < 0) fail(key, "must not be negative, got " + quantity(v, unit));
  };
  positive("material.density", c.material.density_kg_m3, "kg/m^3");
  positive("material.thickness", c.material.thickness_m, "m");
  positive("test.cylinder_diameter", c.test.cylinder_diameter_m, "m");
  positive("test.cylinder_height", c.test.cylinder_height_m, "m");
  positive("test.plate_width", c.test.plate_width_m, "m");
  positive("test.lift_speed", c.test.lift_speed_m_s, "m/s");
  non_negative("test.fill_height", c.test.fill_height_m, "m");
  if (c.test.plate_width_m < c.test.cylinder_diameter_m) {
    fail("test.plate_width", "= " + quantity(c.test.plate_width_m, "m") +
                                 " must be at least the cylinder diameter (" +
                                 quantity(c.test.cylinder_diameter_m, "m") + ")");
  }
  if (c.test.fill_height() > c.test.cylinder_height_m) {
    fail("test.fill_height", "= " + quantity(c.test.fill_height_m, "m") +
                                 " must not exceed the cylinder height (" +
                                 quantity(c.test.cylinder_height_m, "m") + ")");
  }
  if (!(c.test.porosity > 0.1 && c.test.porosity < 0.9)) {
    fail("test.porosity",
         "= " + quantity(c.test.porosity, "-") +
             " must be in (0.1, 0.9) (a 2D porosity: 1 - disk area / region area)");
  }
  check_sizes(c, fail);
  check_stiffness_form(c, fail);
  non_negative("solver.time_step", c.solver.time_step_s, "s");
  if (!(c.solver.time_step_safety > 0 && c.solver.time_step_safety <= 1)) {
    fail("solver.time_step_safety", "must be in (0, 1]");
  }
  non_negative("solver.min_steps_per_contact", c.solver.min_steps_per_contact, "-");
  non_negative("solver.blowup_speed", c.solver.blowup_speed_m_s, "m/s");
  non_negative("solver.gravity", c.solver.gravity_m_s2, "m/s^2");
  positive("solver.rest_speed", c.solver.rest_speed_m_s, "m/s");
  non_negative("solver.settle_time_limit", c.solver.settle_time_limit_s, "s");
  non_negative("solver.rest_time_limit", c.solver.rest_time_limit_s, "s");
  non_negative("solver.lift_time_limit", c.solver.lift_time_limit_s, "s");
  positive("solver.check_interval", c.solver.check_interval_s, "s");
  non_negative("measure.column_width", c.measure.column_width_m, "m");
  if (!(c.measure.fit_low >= 0 && c.measure.fit_low < c.measure.fit_high &&
        c.measure.fit_high <= 1)) {
    fail("measure.fit_low", "and measure.fit_high must satisfy 0 <= fit_low < fit_high <= 1");
  }
  // The contact law's own ranges (friction, damping, Hamaker), named by their keys here.
  static const std::map<std::string, std::string> engine_to_key = {
      {"contact.effective_modulus_pa", "material.effective_modulus"},
      {"contact.stiffness_ratio", "material.stiffness_ratio"},
      {"contact.normal_stiffness_n_per_m", "material.normal_stiffness"},
      {"contact.shear_stiffness_n_per_m", "material.shear_stiffness"},
      {"contact.normal_damping_ratio", "material.normal_damping"},
      {"contact.shear_damping_ratio", "material.shear_damping"},
      {"contact.rolling_damping_ratio", "material.rolling_damping"},
      {"contact.friction", "material.friction"},
      {"contact.wall_friction", "material.wall_friction"},
      {"contact.rolling_resistance", "material.rolling_resistance"},
      {"contact.wall_rolling_resistance", "material.wall_rolling_resistance"},
      {"contact.hamaker_j", "material.hamaker"},
      {"contact.min_separation_m", "material.min_separation"},
      {"contact.vdw_cutoff_m", "material.vdw_cutoff"},
      {"contact.hertz_mindlin.youngs_modulus_pa", "material.youngs_modulus"},
      {"contact.hertz_mindlin.poisson_ratio", "material.poisson_ratio"},
      {"contact.hertz_mindlin.wall_youngs_modulus_pa", "material.wall_youngs_modulus"},
      {"contact.hertz_mindlin.wall_poisson_ratio", "material.wall_poisson_ratio"},
      {"contact.hertz_mindlin.restitution", "material.restitution"},
      {"contact.hertz_mindlin.wall_restitution", "material.wall_restitution"},
      {"contact.hertz_mindlin.impact_speed_m_s", "material.impact_speed"},
      {"contact.hertz_mindlin.work_of_adhesion_j_m2", "material.work_of_adhesion"},
      {"contact.hertz_mindlin.cohesion_energy_density_j_m3", "material.cohesion_energy_density"}};
  try {
    c.material.contact.validate();
  } catch (const engine::DefinitionError& e) {
    const auto it = engine_to_key.find(e.field());
    const std::string key = it == engine_to_key.end() ? e.field() : it->second;
    std::string message = e.what();
    message = message.substr(message.find(": ") + 2);
    fail(key, message);
  }
  if (c.material.contact.law == engine::ContactLawKind::hertz_mindlin &&
      c.material.mass_model != engine::MassModel::sphere) {
    fail("material.contact_law",
         "= \"hertz_mindlin\" needs material.mass_model = \"sphere\" (" +
             c.where("material.mass_model") +
             " is \"disk\"): Hertz's law is that of spheres touching at a point, disks of "
             "thickness t touch along a line (docs/contact_laws.md)");
  }
  if (c.material.contact.law == engine::ContactLawKind::linear &&
      c.material.contact.hertz_mindlin.rolling_model != engine::RollingModel::rrlinear) {
    fail("material.rolling_model",
         std::string("= \"") + engine::to_string(c.material.contact.hertz_mindlin.rolling_model) +
             "\" needs material.contact_law = \"hertz_mindlin\": the linear law's rolling "
             "resistance is the paper's rrlinear");
  }
  if (c.material.contact.law == engine::ContactLawKind::linear &&
      c.material.contact.hertz_mindlin.cohesion_model != engine::CohesionModel::hamaker) {
    fail("material.cohesion_model",
         std::string("= \"") + engine::to_string(c.material.contact.hertz_mindlin.cohesion_model) +
             "\" needs material.contact_law = \"hertz_mindlin\": the linear law's adhesion is "
             "the paper's Hamaker van der Waals");
  }
  if (c.material.damping.local < 0 || c.material.damping.local >= 1) {
    fail("material.local_damping", "must be in [0, 1)");
  }
  non_negative("material.global_damping", c.material.damping.global_rate_per_s, "1/s");
  check_shear(c, fail);
}

namespace {

// The keys as TOML, one line each with its unit and meaning; a key of the form not in use is left
// out, or written as a comment when `comment_unwritten` (the documented defaults).
std::string toml_lines(const TestConfig& config, const std::string& heading,
                       bool comment_unwritten) {
  std::ostringstream out;
  out << heading;
  std::string section;
  for (const KeySpec& spec : key_table()) {
    const bool written = !spec.written || spec.written(config);
    if (!written && !comment_unwritten) continue;
    const std::string this_section = spec.key.substr(0, spec.key.find('.'));
    if (this_section != section) {
      section = this_section;
      out << "\n[" << section << "]\n";
    }
    const std::string line = std::string(written ? "" : "# ") +
                             spec.key.substr(spec.key.find('.') + 1) + " = " + spec.get(config);
    out << line << std::string(line.size() < 36 ? 36 - line.size() : 1, ' ') << "# "
        << (spec.unit == "-" ? "" : "[" + spec.unit + "] ") << spec.doc << "\n";
  }
  return out.str();
}

}  // namespace

std::string documented_defaults() {
  return toml_lines(
      TestConfig{},
      "# Repose test configuration: every key with its default value and unit.\n"
      "# Copy what you change into your own file; keys left out take these values.\n"
      "# The stiffness is given either as effective_modulus and stiffness_ratio or\n"
      "# as normal_stiffness and shear_stiffness (commented out here), not both.\n"
      "# The Hertz-Mindlin keys (contact_law = \"hertz_mindlin\" and those after it,\n"
      "# up to cohesion_energy_density) are commented out too: they apply to that law only\n"
      "# (docs/contact_laws.md).\n",
      true);
}

std::string to_toml(const TestConfig& config, const std::string& heading) {
  return toml_lines(config, heading, false);
}

}  // namespace repose::study
