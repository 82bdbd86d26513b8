// Test configuration files: keys, defaults, overrides and clear refusals with file, line and key.
#include "study/aor/test_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/world.hpp"
#include "engine_scenes.hpp"
#include "study/common/number_text.hpp"

namespace repose::test {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "repose_config_tests";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, const std::vector<study::Override>& o = {}) {
  try {
    study::load_test_config(path, o);
  } catch (const study::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TestConfig, ShippedDesignLoadsWithThePapersValues) {
  const study::TestConfig c =
      study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  EXPECT_DOUBLE_EQ(c.material.contact.effective_modulus_pa, 1e7);
  EXPECT_DOUBLE_EQ(c.material.contact.stiffness_ratio, 1.5);
  EXPECT_DOUBLE_EQ(c.material.contact.friction, 0.5);
  EXPECT_DOUBLE_EQ(c.psd.min_m, 20e-6);
  EXPECT_DOUBLE_EQ(c.psd.max_m, 100e-6);
  EXPECT_DOUBLE_EQ(c.test.cylinder_diameter_m, 2e-3);
  EXPECT_DOUBLE_EQ(c.test.lift_speed_m_s, 6e-3);
  EXPECT_EQ(c.material.mass_model, engine::MassModel::disk);
  EXPECT_EQ(c.test.fill, study::FillMethod::porosity);  // Table 5: porosity 0.30
  EXPECT_DOUBLE_EQ(c.test.porosity, 0.30);
  EXPECT_EQ(study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick.toml").test.fill,
            study::FillMethod::dense);
  EXPECT_NO_THROW(study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick.toml"));
}

TEST(TestConfig, UnknownKeyNamesFileLineAndSuggestsTheNearestKey) {
  const std::string path =
      write_config("unknown.toml", "[material]\ndensity = 1000.0\nfricton = 0.4\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("material.fricton"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'material.friction'"), std::string::npos) << e;
  const std::string section = error_of(write_config("section.toml", "[materials]\nx = 1\n"));
  EXPECT_NE(section.find("materials.x"), std::string::npos) << section;
}

TEST(TestConfig, BadValuesAreRefusedWithTheirLine) {
  const std::string swapped =
      error_of(write_config("swapped.toml", "[psd]\nmin = 100e-6\nmax = 20e-6\n"));
  EXPECT_NE(swapped.find(":3: psd.max"), std::string::npos) << swapped;
  EXPECT_NE(swapped.find("larger than psd.min"), std::string::npos) << swapped;
  const std::string density =
      error_of(write_config("density.toml", "[material]\n\ndensity = -5.0\n"));
  EXPECT_NE(density.find(":3: material.density must be positive, got -5 kg/m^3"), std::string::npos)
      << density;
  const std::string plate = error_of(
      write_config("plate.toml", "[test]\ncylinder_diameter = 2e-3\nplate_width = 1e-3\n"));
  EXPECT_NE(plate.find(":3: test.plate_width = 0.001 m must be at least the cylinder diameter "
                       "(0.002 m)"),
            std::string::npos)
      << plate;
  const std::string type = error_of(write_config("type.toml", "[material]\nfriction = \"high\"\n"));
  EXPECT_NE(type.find(":2: material.friction must be a number"), std::string::npos) << type;
  const std::string kind = error_of(write_config("kind.toml", "[psd]\nkind = \"normal\"\n"));
  EXPECT_NE(kind.find("must be one of uniform, gaussian"), std::string::npos) << kind;
  const std::string syntax = error_of(write_config("syntax.toml", "[psd]\nmin = = 3\n"));
  EXPECT_NE(syntax.find("syntax.toml:2"), std::string::npos) << syntax;
  const std::string missing = error_of("/nonexistent/file.toml");
  EXPECT_NE(missing.find("/nonexistent/file.toml"), std::string::npos) << missing;
  const std::string negative_friction =
      error_of(write_config("mu.toml", "[material]\nwall_friction = -0.1\n"));
  EXPECT_NE(negative_friction.find(":2: material.wall_friction must not be negative"),
            std::string::npos)
      << negative_friction;
}

TEST(TestConfig, APorosityOutsideTheOpenRangeIsRefusedWithItsLine) {
  for (const char* value : {"0.1", "0.9", "0.05", "1.2"}) {
    const std::string e = error_of(write_config(
        "porosity.toml", std::string("[test]\nfill = \"porosity\"\nporosity = ") + value + "\n"));
    EXPECT_NE(e.find("porosity.toml:3: test.porosity = "), std::string::npos) << e;
    EXPECT_NE(e.find("must be in (0.1, 0.9)"), std::string::npos) << e;
  }
  const std::string fill = error_of(write_config("fill.toml", "[test]\nfill = \"loose\"\n"));
  EXPECT_NE(fill.find(":2: test.fill must be one of dense, porosity"), std::string::npos) << fill;
  EXPECT_EQ(study::default_test_config({{"test.fill", "porosity"}, {"test.porosity", "0.4"}})
                .test.porosity,
            0.4);
}

TEST(TestConfig, OverridesApplyAndAreNamedInErrors) {
  const std::string path = write_config("plain.toml", "[psd]\nmin = 20e-6\n");
  const study::TestConfig c = study::load_test_config(
      path, {study::parse_override("psd.kind=gaussian"), study::parse_override("psd.max=60e-6"),
             study::parse_override("material.mass_model=\"sphere\"")});
  EXPECT_EQ(c.psd.kind, study::PsdKind::gaussian);
  EXPECT_DOUBLE_EQ(c.psd.max_m, 60e-6);
  EXPECT_EQ(c.material.mass_model, engine::MassModel::sphere);
  const std::string e = error_of(path, {study::parse_override("psd.max=10e-6")});
  EXPECT_NE(e.find("--set psd.max: psd.max"), std::string::npos) << e;
  EXPECT_THROW(study::parse_override("no-equals-sign"), study::ConfigError);
  const std::string unknown = error_of(path, {study::parse_override("test.lift_sped=1")});
  EXPECT_NE(unknown.find("did you mean 'test.lift_speed'"), std::string::npos) << unknown;
}

TEST(TestConfig, DocumentedDefaultsListEveryKeyAndLoadBack) {
  const std::string text = study::documented_defaults();
  for (const std::string& key : study::known_keys()) {
    const std::string name = key.substr(key.find('.') + 1);
    // The direct stiffness keys, the alternative to the modulus form, and the porosity fill's keys
    // (written only when test.fill = "porosity") and the shear test's (written only when one is
    // set) are listed commented out, and so are the Hertz-Mindlin law's (written only under it)
    // and those of the test in space (written only when test.dimensions = 3).
    const std::set<std::string> hertz_mindlin = {
        "contact_law",         "youngs_modulus",     "poisson_ratio",    "restitution",
        "wall_youngs_modulus", "wall_poisson_ratio", "wall_restitution", "impact_speed",
        "rolling_model",       "cohesion_model",     "work_of_adhesion", "cohesion_energy_density"};
    const bool alternative = name == "normal_stiffness" || name == "shear_stiffness" ||
                             name == "fill" || name == "porosity" || key.rfind("shear.", 0) == 0 ||
                             name == "dimensions" || name == "directions" ||
                             hertz_mindlin.count(name) > 0;
    EXPECT_NE(text.find("\n" + std::string(alternative ? "# " : "") + name + " = "),
              std::string::npos)
        << key;
  }
  const study::TestConfig c = study::load_test_config(write_config("defaults.toml", text));
  const study::TestConfig d;
  EXPECT_DOUBLE_EQ(c.material.contact.hamaker_j, d.material.contact.hamaker_j);
  EXPECT_DOUBLE_EQ(c.solver.rest_speed_m_s, d.solver.rest_speed_m_s);
  EXPECT_EQ(c.psd.kind, d.psd.kind);
}

TEST(TestConfig, MessagesShowTheValueWithItsUnitAndHintAtMetres) {
  // psd.min = 20 meant in um: the message blames psd.min, not psd.max, with both values in m.
  const std::string um = error_of(write_config("um.toml", "[psd]\nmin = 20\nmax = 100e-6\n"));
  EXPECT_NE(um.find(":2: psd.min = 20 m must be smaller than psd.max = 0.0001 m"),
            std::string::npos)
      << um;
  EXPECT_NE(um.find("20 um is 20e-6"), std::string::npos) << um;
  const std::string both = error_of(write_config("both_um.toml", "[psd]\nmin = 20\nmax = 120\n"));
  EXPECT_NE(both.find(":3: psd.max = 120 m must be smaller than the cylinder diameter "
                      "(test.cylinder_diameter = 0.002 m)"),
            std::string::npos)
      << both;
  const std::string speed = error_of(write_config("speed.toml", "[test]\nlift_speed = -0.5\n"));
  EXPECT_NE(speed.find("test.lift_speed must be positive, got -0.5 m/s"), std::string::npos)
      << speed;
}

// The stiffness in its direct form: kn and ks in N/m for every contact.
std::string direct_stiffness_toml(double kn, double ks) {
  return "[material]\nnormal_stiffness = " + study::round_trip_text(kn) +
         "\nshear_stiffness = " + study::round_trip_text(ks) + "\n";
}

TEST(TestConfig, DirectStiffnessKeysSelectTheDirectFormAndRoundTrip) {
  const study::TestConfig c =
      study::load_test_config(write_config("direct.toml", direct_stiffness_toml(200.0, 80.0)));
  EXPECT_EQ(c.material.contact.stiffness_input, engine::StiffnessInput::direct);
  const engine::SpringStiffness k =
      engine::spring_stiffness(c.material.contact, engine::MassModel::disk, 1.0, 1e-4, 2e-4);
  EXPECT_EQ(k.kn, 200.0);
  EXPECT_EQ(k.ks, 80.0);
  // The effective configuration writes the direct form only, and loads back to it.
  const std::string text = study::to_toml(c, "");
  EXPECT_NE(text.find("normal_stiffness = 200.0"), std::string::npos) << text;
  EXPECT_EQ(text.find("effective_modulus"), std::string::npos) << text;
  const study::TestConfig back = study::load_test_config(write_config("direct_back.toml", text));
  EXPECT_EQ(study::to_toml(back, ""), text);
  // The modulus form (every existing configuration) writes no direct key: its text, and the
  // fingerprints hashed from it, are as before the direct keys existed.
  const std::string modulus = study::to_toml(study::TestConfig{}, "");
  EXPECT_EQ(modulus.find("normal_stiffness"), std::string::npos) << modulus;
  EXPECT_EQ(modulus.find("shear_stiffness"), std::string::npos) << modulus;
}

TEST(TestConfig, HertzMindlinKeysSelectTheLawAndRoundTrip) {
  const study::TestConfig c = study::load_test_config(
      write_config("hertz.toml",
                   "[material]\ncontact_law = \"hertz_mindlin\"\nmass_model = \"sphere\"\n"
                   "youngs_modulus = 5e6\npoisson_ratio = 0.25\nrestitution = 0.6\n"
                   "wall_youngs_modulus = 2e8\nimpact_speed = 0.5\n"));
  const engine::ContactModelDef& contact = c.material.contact;
  EXPECT_EQ(contact.law, engine::ContactLawKind::hertz_mindlin);
  EXPECT_EQ(contact.hertz_mindlin.youngs_modulus_pa, 5e6);
  EXPECT_EQ(contact.hertz_mindlin.poisson_ratio, 0.25);
  EXPECT_EQ(contact.hertz_mindlin.restitution, 0.6);
  EXPECT_EQ(contact.hertz_mindlin.wall_youngs_modulus(), 2e8);
  EXPECT_EQ(contact.hertz_mindlin.wall_poisson(), 0.25);  // unset: the particles'
  EXPECT_EQ(contact.hertz_mindlin.wall_restitution_or_default(), 0.6);
  EXPECT_EQ(contact.hertz_mindlin.impact_speed_m_s, 0.5);
  // Written with the law's keys, without the linear law's springs and dashpots; loads back.
  const std::string text = study::to_toml(c, "");
  EXPECT_NE(text.find("contact_law = \"hertz_mindlin\""), std::string::npos) << text;
  EXPECT_NE(text.find("wall_poisson_ratio = 0.25"), std::string::npos) << text;
  EXPECT_EQ(text.find("effective_modulus"), std::string::npos) << text;
  EXPECT_EQ(text.find("normal_damping"), std::string::npos) << text;
  const study::TestConfig back = study::load_test_config(write_config("hertz_back.toml", text));
  EXPECT_EQ(study::to_toml(back, ""), text);
  // A linear-law configuration (every existing one) writes none of the Hertz-Mindlin keys: its
  // text, and the fingerprints hashed from it, are as before the law existed.
  const std::string linear = study::to_toml(study::TestConfig{}, "");
  for (const char* key :
       {"contact_law", "youngs_modulus", "poisson_ratio", "restitution", "impact_speed"}) {
    EXPECT_EQ(linear.find(key), std::string::npos) << key;
  }
  // Saying the default aloud changes nothing in the text.
  const study::TestConfig explicit_linear = study::load_test_config(
      write_config("explicit_linear.toml", "[material]\ncontact_law = \"linear\"\n"));
  EXPECT_EQ(study::to_toml(explicit_linear, ""), linear);
}

TEST(TestConfig, HertzMindlinNeedsSpheresAndValidConstants) {
  const std::string disk =
      error_of(write_config("hertz_disk.toml", "[material]\ncontact_law = \"hertz_mindlin\"\n"));
  EXPECT_NE(disk.find(":2: material.contact_law = \"hertz_mindlin\" needs material.mass_model = "
                      "\"sphere\""),
            std::string::npos)
      << disk;
  const std::string nu =
      error_of(write_config("hertz_nu.toml",
                            "[material]\ncontact_law = \"hertz_mindlin\"\nmass_model = "
                            "\"sphere\"\npoisson_ratio = 0.6\n"));
  EXPECT_NE(nu.find(":4: material.poisson_ratio must be in (-1, 0.5), got 0.6"), std::string::npos)
      << nu;
  const std::string e =
      error_of(write_config("hertz_e.toml",
                            "[material]\ncontact_law = \"hertz_mindlin\"\nmass_model = "
                            "\"sphere\"\nwall_restitution = 0\n"));
  EXPECT_NE(e.find(":4: material.wall_restitution must be in (0, 1], got 0"), std::string::npos)
      << e;
  const std::string jkr_hamaker =
      error_of(write_config("hertz_jkr.toml",
                            "[material]\ncontact_law = \"hertz_mindlin\"\nmass_model = \"sphere\"\n"
                            "cohesion_model = \"jkr\"\nwork_of_adhesion = 0.05\n"));
  EXPECT_NE(jkr_hamaker.find("material.hamaker (default) must be 0 with the jkr cohesion model"),
            std::string::npos)
      << jkr_hamaker;
  const std::string jkr_w =
      error_of(write_config("hertz_jkr_w.toml",
                            "[material]\ncontact_law = \"hertz_mindlin\"\nmass_model = \"sphere\"\n"
                            "cohesion_model = \"jkr\"\nhamaker = 0\n"));
  EXPECT_NE(jkr_w.find("material.work_of_adhesion (default) must be positive"), std::string::npos)
      << jkr_w;
  const std::string linear_jkr =
      error_of(write_config("linear_jkr.toml", "[material]\ncohesion_model = \"jkr\"\n"));
  EXPECT_NE(linear_jkr.find(":2: material.cohesion_model = \"jkr\" needs material.contact_law"),
            std::string::npos)
      << linear_jkr;
  // A linear-law base may carry the constants of a level that switches law: they are checked too.
  const std::string linear_nu =
      error_of(write_config("linear_nu.toml", "[material]\npoisson_ratio = 0.6\n"));
  EXPECT_NE(linear_nu.find(":2: material.poisson_ratio must be in (-1, 0.5), got 0.6"),
            std::string::npos)
      << linear_nu;
  const std::string law =
      error_of(write_config("hertz_law.toml", "[material]\ncontact_law = \"hertz\"\n"));
  EXPECT_NE(law.find("must be one of linear, hertz_mindlin"), std::string::npos) << law;
}

TEST(TestConfig, BothStiffnessFormsOrHalfTheDirectFormAreRefused) {
  const std::string both =
      error_of(write_config("both_forms.toml",
                            "[material]\neffective_modulus = 1e5\nnormal_stiffness = 100.0\n"
                            "shear_stiffness = 50.0\n"));
  EXPECT_NE(both.find(":3: material.normal_stiffness and "), std::string::npos) << both;
  EXPECT_NE(both.find(":2: material.effective_modulus are both given"), std::string::npos) << both;
  const std::string ratio =
      error_of(write_config("ratio.toml", "[material]\nstiffness_ratio = 2.0\n"),
               {study::parse_override("material.normal_stiffness=100"),
                study::parse_override("material.shear_stiffness=50")});
  EXPECT_NE(ratio.find("both given"), std::string::npos) << ratio;
  const std::string half =
      error_of(write_config("half.toml", "[material]\nnormal_stiffness = 100.0\n"));
  EXPECT_NE(half.find(":2: material.normal_stiffness needs material.shear_stiffness too"),
            std::string::npos)
      << half;
  const std::string zero = error_of(write_config("zero.toml", direct_stiffness_toml(0.0, 50.0)));
  EXPECT_NE(zero.find(":2: material.normal_stiffness must be positive"), std::string::npos) << zero;
}

// A wall-free scene of equal disks with the contact law of a configuration: they collide, slide
// and roll; the state hash after a few thousand steps identifies the run.
std::uint64_t equal_disk_run(const study::TestConfig& c, double radius_m, double* time_step_s) {
  engine::WorldDef def = bare_world(c.material.mass_model);
  def.thickness_m = c.material.thickness_m;
  def.contact = c.material.contact;
  def.contact.hamaker_j = 0;  // the stiffness is what is compared
  def.particles = random_disks(60, radius_m, radius_m, 20 * radius_m, 20 * radius_m, 0.05, 7);
  for (engine::ParticleDef& p : def.particles) p.density_kg_m3 = c.material.density_kg_m3;
  engine::World world(def);
  std::size_t contacts = 0;
  for (int s = 0; s < 3000; ++s) {
    world.step();
    contacts += world.observe().contact_count;
  }
  EXPECT_GT(contacts, 1000u) << "the disks must touch for the stiffness to matter";
  *time_step_s = world.time_step_s();
  return world.state_hash();
}

// kn = A E* / L between two equal disks, A = 2 r t, L = R1 + R2 = 2 r (PFC deformability, as
// engine/laws/linear_rolling_vdw.cpp computes it), ks = kn / kappa: the direct keys with these
// values make the same run of equal disks as the modulus form. (Not the same AOR test: a wall
// contact has L = R, twice the particles' kn under the modulus form, one kn under the direct.)
TEST(TestConfig, DirectStiffnessEqualToTheModulusFormGivesTheSameRun) {
  const double radius_m = 0.25e-3, thickness_m = 1.0, modulus_pa = 1e5, kappa = 1.5;
  const study::TestConfig modulus = study::load_test_config(
      write_config("modulus_form.toml",
                   "[material]\neffective_modulus = 1e5\nstiffness_ratio = 1.5\n"
                   "friction = 0.4\nrolling_resistance = 0.3\nnormal_damping = 0.2\n"));
  const double kn = 2 * radius_m * thickness_m * modulus_pa / (radius_m + radius_m);
  const double ks = kn / kappa;
  EXPECT_NEAR(kn, thickness_m * modulus_pa, 1e-9 * kn);  // kn = t E*, whatever the radius
  const auto direct_config = [&](double kn_n_m) {
    return study::load_test_config(
        write_config("direct_form.toml",
                     direct_stiffness_toml(kn_n_m, ks) +
                         "friction = 0.4\nrolling_resistance = 0.3\nnormal_damping = 0.2\n"));
  };
  const study::TestConfig direct = direct_config(kn);
  const engine::SpringStiffness from_modulus = engine::spring_stiffness(
      modulus.material.contact, engine::MassModel::disk, thickness_m, radius_m, radius_m);
  EXPECT_EQ(from_modulus.kn, kn);
  EXPECT_EQ(from_modulus.ks, ks);
  double dt_modulus = 0, dt_direct = 0, dt_stiffer = 0;
  const std::uint64_t a = equal_disk_run(modulus, radius_m, &dt_modulus);
  const std::uint64_t b = equal_disk_run(direct, radius_m, &dt_direct);
  EXPECT_EQ(dt_modulus, dt_direct);
  EXPECT_EQ(a, b) << "the same springs must give the same run, bit for bit";
  // The hash tells a 1 % stiffer spring apart (the comparison above is not vacuous).
  const std::uint64_t stiffer = equal_disk_run(direct_config(1.01 * kn), radius_m, &dt_stiffer);
  EXPECT_NE(a, stiffer);
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

TEST(TestConfig, TheTestInSpaceNeedsSpheresAndThePorosityFill) {
  const std::string base = "[test]\ndimensions = 3\n";
  const std::string no_spheres =
      error_of(write_config("d3_disk.toml", base + "fill = \"porosity\"\n"));
  EXPECT_NE(no_spheres.find("d3_disk.toml:2: test.dimensions"), std::string::npos) << no_spheres;
  EXPECT_NE(no_spheres.find("mass_model = \"sphere\""), std::string::npos) << no_spheres;
  const std::string dense =
      error_of(write_config("d3_dense.toml", base + "[material]\nmass_model = \"sphere\"\n"));
  EXPECT_NE(dense.find("test.fill = \"porosity\""), std::string::npos) << dense;
  const std::string four = error_of(write_config("d4.toml", "[test]\ndimensions = 4\n"));
  EXPECT_NE(four.find("d4.toml:2: test.dimensions must be 2"), std::string::npos) << four;
  const std::string fraction = error_of(write_config("d25.toml", "[test]\ndimensions = 2.5\n"));
  EXPECT_NE(fraction.find("must be an integer"), std::string::npos) << fraction;
  // measure.directions is ignored in 2D (a design's level may switch a 3D base to 2D), and not
  // written there.
  const study::TestConfig plane =
      study::load_test_config(write_config("d2dir.toml", "[measure]\ndirections = 3\n"));
  EXPECT_EQ(study::to_toml(plane, "").find("directions"), std::string::npos);
  const std::string none = error_of(
      write_config("d3dir.toml", base + "fill = \"porosity\"\n[material]\nmass_model = \"sphere\"\n"
                                        "[measure]\ndirections = 0\n"));
  EXPECT_NE(none.find("measure.directions must be from 1 to 36"), std::string::npos) << none;
  const std::string hertz = error_of(
      write_config("d3hm.toml", base + "fill = \"porosity\"\n[material]\nmass_model = \"sphere\"\n"
                                       "contact_law = \"hertz_mindlin\"\n"));
  EXPECT_NE(hertz.find("not yet available with test.dimensions = 3"), std::string::npos) << hertz;
}

TEST(TestConfig, TheShippedDesignInSpaceLoadsAndRoundTripsWhileThePlaneTextIsUnchanged) {
  const study::TestConfig c = study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick3d.toml");
  EXPECT_EQ(c.test.dimensions, 3);
  EXPECT_EQ(c.measure.directions, 3);
  const std::string text = study::to_toml(c, "");
  EXPECT_NE(text.find("dimensions = 3"), std::string::npos);
  EXPECT_NE(text.find("directions = 3"), std::string::npos);
  const study::TestConfig back = study::load_test_config(write_config("quick3d_back.toml", text));
  EXPECT_EQ(study::to_toml(back, ""), text);
  // A 2D configuration does not mention the keys of space, so its text and fingerprints are what
  // they were before they existed.
  const std::string plane =
      study::to_toml(study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick.toml"), "");
  EXPECT_EQ(plane.find("dimensions"), std::string::npos);
  EXPECT_EQ(plane.find("directions"), std::string::npos);
}

}  // namespace
}  // namespace repose::test
