// The key table of the test configuration (see config_keys.hpp).
#include "study/aor/config_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

#include "study/common/number_text.hpp"

namespace repose::study::config_keys {

namespace {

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

// contact_law = "linear" alone, the default said aloud, writes nothing: the same text and
// fingerprints as a file without it.
bool writes_hertz_mindlin(const TestConfig& c) {
  if (uses_hertz_mindlin(c)) return true;
  return std::any_of(hertz_mindlin_keys().begin(), hertz_mindlin_keys().end(),
                     [&c](const std::string& key) {
                       return key != "material.contact_law" && c.origin.count(key) > 0;
                     });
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

// An integer key.
KeySpec integer(std::string key, std::string unit, std::string doc,
                std::function<int&(TestConfig&)> field) {
  return {std::move(key), std::move(unit), std::move(doc),
          [field](TestConfig& c, const toml::node& n) {
            const auto v = n.value_exact<std::int64_t>();
            if (!v || *v < -1000000 || *v > 1000000) {
              throw std::invalid_argument("must be an integer");
            }
            field(c) = static_cast<int>(*v);
          },
          [field](const TestConfig& c) {
            TestConfig copy = c;
            return std::to_string(field(copy));
          }};
}

// A key of the test in space, written only when test.dimensions = 3, so that the text of a 2D
// configuration (even one that says dimensions = 2), and its fingerprints, are what they were
// before 3D existed.
KeySpec space_key(KeySpec spec) {
  spec.written = [](const TestConfig& c) { return c.test.dimensions == 3; };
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

// [material], the Hertz-Mindlin law (docs/contact_laws.md), its elastic constants and restitution;
// these keys and the sub-models' are written only when in use.
std::vector<KeySpec> hertz_mindlin_material_keys() {
  return {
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
  };
}

// [material], the Hertz-Mindlin law's rolling and adhesion sub-models.
std::vector<KeySpec> hertz_mindlin_submodel_keys() {
  return {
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
  };
}

// [material], the linear law and the keys of both laws: the paper's Table 5 where it gives a value.
std::vector<KeySpec> material_keys() {
  using engine::MassModel;
  return {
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
  };
}

// [psd]: the size distribution.
std::vector<KeySpec> psd_keys() {
  return {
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
  };
}

// [test]: the paper's Figure 9.
std::vector<KeySpec> test_keys() {
  return {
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
      space_key(integer("test.dimensions", "-",
                        "2: disks in the plane (PFC2D); 3: spheres in a tube on a round plate "
                        "(needs mass_model = \"sphere\", fill = \"porosity\")",
                        [](TestConfig& c) -> int& { return c.test.dimensions; })),
  };
}

// [solver] and [measure].
std::vector<KeySpec> solver_and_measure_keys() {
  return {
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
      space_key(integer("measure.directions", "-",
                        "3D: vertical planes the cone is measured in, at 0, 360/K, ... degrees "
                        "(Table 1: 3; ignored in 2D)",
                        [](TestConfig& c) -> int& { return c.measure.directions; })),
  };
}

// [shear]: the virtual direct shear test (docs/shear.md), written only when used.
std::vector<KeySpec> shear_keys() {
  return {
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
}

}  // namespace

const std::vector<KeySpec>& key_table() {
  static const std::vector<KeySpec> table = [] {
    // [material]: the paper's Table 5 where it gives a value.
    std::vector<KeySpec> keys = {
        number("material.density", "kg/m^3", "particle density (Table 5)",
               [](TestConfig& c) -> double& { return c.material.density_kg_m3; }),
    };
    for (std::vector<KeySpec> (*section)() :
         {hertz_mindlin_material_keys, hertz_mindlin_submodel_keys, material_keys, psd_keys,
          test_keys, solver_and_measure_keys, shear_keys}) {
      std::vector<KeySpec> more = section();
      keys.insert(keys.end(), more.begin(), more.end());
    }
    return keys;
  }();
  return table;
}

const KeySpec* find_key(const std::string& key) {
  for (const KeySpec& spec : key_table()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

}  // namespace repose::study::config_keys
