#include "study/aor/blowup_guard.hpp"

#include <cmath>
#include <cstdio>

#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

std::string where(const engine::World& world, const char* phase) {
  char text[128];
  std::snprintf(text, sizeof text,
                "numerical blow-up in the %s phase at step %lld (t = %.6g s): ", phase,
                static_cast<long long>(world.step_count()), world.time_s());
  return text;
}

}  // namespace

double BlowUpGuard::available_energy_j(const engine::World& world) const {
  const engine::Observables o = world.observe();
  const engine::Particles& p = world.particles();
  double potential = 0;  // m g (y - floor), J
  for (std::size_t i = 0; i < p.size(); ++i) {
    potential += p.mass[i] * limits_.gravity_m_s2 * (p.position[i].y() - limits_.floor_height_m);
  }
  return o.kinetic_j() + o.elastic_energy_j + potential;
}

void BlowUpGuard::start_phase(const engine::World& world, const char* phase, bool no_input) {
  phase_ = phase;
  energy_test_ = no_input;
  if (no_input) budget_j_ = available_energy_j(world);
}

void BlowUpGuard::check(const engine::World& world) const {
  const engine::Particles& p = world.particles();
  const double max_speed_sq = limits_.max_speed_m_s * limits_.max_speed_m_s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const engine::Vec& x = p.position[i];
    const engine::Vec& v = p.velocity[i];
    const std::string particle = "particle " + std::to_string(p.id[i]);
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(v.x()) ||
        !std::isfinite(v.y()) || !std::isfinite(p.angular_velocity[i])) {
      throw SimulationBlowUp(
          where(world, phase_) + particle + " has a non-finite position or velocity",
          world.step_count());
    }
    if (v.squaredNorm() > max_speed_sq) {
      throw SimulationBlowUp(where(world, phase_) + particle + " moves at " +
                                 significant_digits_text(v.norm(), 4) +
                                 " m/s, above solver.blowup_speed = " +
                                 significant_digits_text(limits_.max_speed_m_s, 4) + " m/s",
                             world.step_count());
    }
    if (std::abs(x.x()) > limits_.half_width_m || x.y() > limits_.max_height_m) {
      throw SimulationBlowUp(where(world, phase_) + particle + " left the test's domain (at x = " +
                                 significant_digits_text(x.x(), 4) +
                                 " m, y = " + significant_digits_text(x.y(), 4) + " m)",
                             world.step_count());
    }
  }
  if (energy_test_) {
    const engine::Observables o = world.observe();
    if (o.kinetic_j() > 2 * budget_j_) {
      throw SimulationBlowUp(where(world, phase_) + "the kinetic energy " +
                                 significant_digits_text(o.kinetic_j(), 4) +
                                 " J exceeds twice the energy available at the start of the "
                                 "phase (" +
                                 significant_digits_text(budget_j_, 4) + " J) with no wall moving",
                             world.step_count());
    }
  }
}

}  // namespace repose::study
