// The engine world of a test configuration (see test_world.hpp).
#include "study/aor/test_world.hpp"

namespace repose::study {

namespace {

// What both spaces take from the configuration: the contact law, damping, time step, deletion.
template <class Def>
void set_common(const TestConfig& config, double deletion_height_m, Def& def) {
  def.contact = config.material.contact;
  def.damping = config.material.damping;
  def.time_step_s = config.solver.time_step_s;
  def.time_step_safety = config.solver.time_step_safety;
  def.min_steps_per_contact = config.solver.min_steps_per_contact;
  def.deletion_height_m = deletion_height_m;
}

}  // namespace

engine::WorldDef test_world_definition(const TestConfig& config,
                                       const std::vector<DepositedDisk>& disks,
                                       double deletion_height_m) {
  engine::WorldDef def;
  def.mass_model = config.material.mass_model;
  def.thickness_m = config.material.thickness_m;
  def.gravity = engine::Vec(0, -config.solver.gravity_m_s2);
  set_common(config, deletion_height_m, def);
  for (const DepositedDisk& d : disks) {
    engine::ParticleDef p;
    p.position = d.position;
    p.radius_m = d.radius_m;
    p.density_kg_m3 = config.material.density_kg_m3;
    def.particles.push_back(p);
  }
  return def;
}

engine::WorldDef3 test_world_definition3(const TestConfig& config,
                                         const std::vector<DepositedSphere>& spheres,
                                         double deletion_height_m) {
  engine::WorldDef3 def;
  def.mass_model = engine::MassModel::sphere;
  def.gravity = engine::Vec3(0, 0, -config.solver.gravity_m_s2);
  set_common(config, deletion_height_m, def);
  for (const DepositedSphere& d : spheres) {
    engine::ParticleDef3 p;
    p.position = d.position;
    p.radius_m = d.radius_m;
    p.density_kg_m3 = config.material.density_kg_m3;
    def.particles.push_back(p);
  }
  return def;
}

}  // namespace repose::study
