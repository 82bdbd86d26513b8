// Cohesive powder in the AOR test (issue 29): the heap is measured without the particles the
// lifted cylinder's walls carry, and the lift ends when the walls clear the heap whatever clings to
// them. The scaled scenario of test_aor_scenario.cpp: about 540 disks of 0.3-0.6 mm in an 8 mm
// cylinder filled to 14 mm, lifted at 50 mm/s onto a 16 mm plate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scaled_aor_config.hpp"
#include "study/aor/aor_test.hpp"

namespace repose::test {
namespace {

using engine::Vec;

// The particles of `world` that place_particles does not put on the walls.
study::HeapMeasurement measure_heap_of(const engine::World& world, const study::TestConfig& c) {
  const std::vector<study::ParticlePlace> place =
      study::place_particles(world.particle_count(), world.contacts(), 0);
  std::vector<Vec> x;
  std::vector<double> r;
  for (std::size_t i = 0; i < place.size(); ++i) {
    if (place[i] == study::ParticlePlace::on_wall) continue;
    x.push_back(world.particles().position[i]);
    r.push_back(world.particles().radius[i]);
  }
  return study::measure_heap(x, r, {c.test.plate_width_m, 0, 0.15, 0.85});
}

TEST(CohesiveAor, DisksGluedToTheLiftedWallsLeaveTheHeapsAngleAsItWas) {
  // A finished non-cohesive run's heap, and the cylinder's walls raised above it (their lower ends
  // 2 mm over the heap) with disks glued to them: a column of 0.5 mm disks pressed into each
  // wall's inner face (overlap 1 um) up its length, a second column on the first, and a chain
  // hanging from each wall's lower end to 0.5 mm above the heap's top. The heap's angle, measured
  // from the same contacts the run's measurement uses, is the heap's alone (to 0.5 deg: the
  // glued disks are all carried); measured with every particle, the glued columns spoil it.
  const study::TestConfig c = scaled({{"solver.seed", "3"}});
  const study::AorResult run = study::run_aor_test(c);
  ASSERT_TRUE(run.heap.ok) << run.heap.problem;
  ASSERT_EQ(run.wall_particles, 0u) << "no cohesion: nothing rides on the walls";
  const double half_d = 0.5 * c.test.cylinder_diameter_m, rg = 0.25e-3, overlap = 1e-6;
  const double bottom = run.heap.heap_height_m + 2e-3, top = bottom + c.test.cylinder_height_m;
  engine::WorldDef def;
  def.mass_model = c.material.mass_model;
  def.contact = c.material.contact;
  def.walls = {{"plate", Vec(-8e-3, 0), Vec(8e-3, 0), Vec(0, 0)},
               {"cylinder_left", Vec(-half_d, bottom), Vec(-half_d, top), Vec(0, 0)},
               {"cylinder_right", Vec(half_d, bottom), Vec(half_d, top), Vec(0, 0)}};
  auto disk = [&def, &c](Vec x, double radius) {
    engine::ParticleDef p;
    p.position = x;
    p.radius_m = radius;
    p.density_kg_m3 = c.material.density_kg_m3;
    def.particles.push_back(p);
  };
  for (std::size_t i = 0; i < run.position.size(); ++i) disk(run.position[i], run.radius[i]);
  std::size_t glued = 0;
  for (double side : {-1.0, 1.0}) {
    const double x1 = side * (half_d - rg + overlap), x2 = x1 - side * (2 * rg - overlap);
    for (double y = bottom + rg; y < top - rg; y += 2 * rg - overlap, glued += 2) {
      disk(Vec(x1, y), rg);
      disk(Vec(x2, y), rg);
    }
    // The hanging chain: its first disk overlaps the wall's lower end.
    for (double y = bottom + rg - 2 * overlap; y > run.heap.heap_height_m + 0.5e-3 + rg;
         y -= 2 * rg - overlap, ++glued) {
      disk(Vec(side * (half_d - rg + overlap), y), rg);
    }
  }
  const engine::World world(def);
  const study::HeapMeasurement heap = measure_heap_of(world, c);
  ASSERT_TRUE(heap.ok) << heap.problem;
  EXPECT_NEAR(heap.aor_mean_deg, run.heap.aor_mean_deg, 0.5);
  EXPECT_NEAR(heap.heap_height_m, run.heap.heap_height_m, 1e-9);
  const std::vector<study::ParticlePlace> place =
      study::place_particles(world.particle_count(), world.contacts(), 0);
  EXPECT_EQ(std::count(place.begin(), place.end(), study::ParticlePlace::on_wall),
            static_cast<std::ptrdiff_t>(glued));
  const study::HeapMeasurement everything = study::measure_heap(
      world.particles().position, world.particles().radius, {c.test.plate_width_m, 0, 0.15, 0.85});
  EXPECT_GT(everything.heap_height_m, 2 * run.heap.heap_height_m);
  EXPECT_TRUE(!everything.ok || std::abs(everything.aor_mean_deg - run.heap.aor_mean_deg) > 3)
      << "the glued disks would have spoilt the measurement: " << everything.aor_mean_deg;
}

TEST(CohesiveAor, ASphereMassModelRunEndsItsLiftAndMeasuresTheHeapBelowTheWalls) {
  // With the sphere mass model the Bond number of these disks is of order 10 to 40: powder clings
  // to the walls. The lift must end (the walls clear the heap) within its limit, the heap be
  // measured, and its height lie below the fill's: before issue 29 the heap height was read from
  // the columns of disks carried up with the walls and the flanks were not found.
  const study::TestConfig c = scaled({{"material.mass_model", "sphere"}, {"solver.seed", "1"}});
  const study::AorResult r = study::run_aor_test(c);
  std::printf(
      "sphere mass model: AOR %.2f deg (%s), heap %.2f mm, on the walls %.3g kg at the end "
      "of the lift, %.3g kg (%zu disks) at the end\n",
      r.heap.aor_mean_deg, study::to_string(r.heap.shape), r.heap.heap_height_m * 1e3,
      r.wall_mass_end_of_lift_kg, r.wall_mass_kg, r.wall_particles);
  ASSERT_TRUE(r.heap.ok) << r.heap.problem;
  EXPECT_TRUE(r.lifted);
  EXPECT_LT(r.heap.heap_height_m, c.test.fill_height());
  EXPECT_EQ(r.wall_particles > 0, r.wall_mass_kg > 0);
  EXPECT_GT(r.heap.aor_mean_deg, 10.0);
}

}  // namespace
}  // namespace repose::test
