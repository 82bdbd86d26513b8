#include "study/aor/blowup_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

template <class W>
std::string where(const W& world, const char* phase) {
  char text[128];
  std::snprintf(text, sizeof text,
                "numerical blow-up in the %s phase at step %lld (t = %.6g s): ", phase,
                static_cast<long long>(world.step_count()), world.time_s());
  return text;
}

}  // namespace

template <class W>
double BlowUpGuard::available_energy_j(const W& world) const {
  constexpr int up = W::Space::kVertical;
  const engine::Observables o = world.observe();
  const auto& p = world.particles();
  double potential = 0;  // m g (height - floor), J
  for (std::size_t i = 0; i < p.size(); ++i) {
    potential += p.mass[i] * limits_.gravity_m_s2 * (p.position[i][up] - limits_.floor_height_m);
  }
  return o.kinetic_j() + o.elastic_energy_j + potential;
}

template <class W>
void BlowUpGuard::start_phase(const W& world, const char* phase, bool no_input) {
  phase_ = phase;
  energy_test_ = no_input;
  if (no_input) budget_j_ = available_energy_j(world);
}

template <class W>
void BlowUpGuard::check(const W& world) const {
  constexpr int up = W::Space::kVertical;
  const auto& p = world.particles();
  const double max_speed_sq = limits_.max_speed_m_s * limits_.max_speed_m_s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.position[i];
    const auto& v = p.velocity[i];
    const std::string particle = "particle " + std::to_string(p.id[i]);
    if (!x.allFinite() || !v.allFinite() || !engine::all_finite(p.angular_velocity[i])) {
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
    double across = 0;  // m, the largest horizontal coordinate
    for (int k = 0; k < x.size(); ++k) {
      if (k != up) across = std::max(across, std::abs(x[k]));
    }
    if (across > limits_.half_width_m || x[up] > limits_.max_height_m) {
      std::string at;
      for (int k = 0; k < x.size(); ++k) {
        at += std::string(at.empty() ? "" : ", ") + "xyz"[k] + " = " +
              significant_digits_text(x[k], 4) + " m";
      }
      throw SimulationBlowUp(
          where(world, phase_) + particle + " left the test's domain (at " + at + ")",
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

template void BlowUpGuard::start_phase(const engine::World&, const char*, bool);
template void BlowUpGuard::start_phase(const engine::World3&, const char*, bool);
template void BlowUpGuard::check(const engine::World&) const;
template void BlowUpGuard::check(const engine::World3&) const;
template double BlowUpGuard::available_energy_j(const engine::World&) const;
template double BlowUpGuard::available_energy_j(const engine::World3&) const;

}  // namespace repose::study
