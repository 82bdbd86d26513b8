// Numerical blow-up detection for a running AOR test (checked at every solver.check_interval).
//
// An explicit DEM integration that goes unstable shows it as non-finite positions or velocities,
// particles far faster than anything the test can produce, particles outside the test's domain,
// or kinetic energy growing with nothing feeding it. Each is a failed run, never a result: check()
// throws SimulationBlowUp with the reason, the step and the simulated time.
//
// The energy test applies while no wall moves (settle and rest): the kinetic energy may then not
// exceed twice the energy available when the phase started, kinetic + elastic + gravitational
// measured from the deletion height (the lowest a particle can go). Van der Waals attraction adds
// at most ~Bo D0/R of m g R per contact, far below that margin. While the cylinder is lifted the
// walls do work on the powder, so only the other three tests apply.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/world.hpp"

namespace repose::study {

struct SimulationBlowUp : std::runtime_error {
  SimulationBlowUp(const std::string& what, std::int64_t step_)
      : std::runtime_error(what), step(step_) {}
  std::int64_t step;
};

struct BlowUpLimits {
  double max_speed_m_s;  // faster is a blow-up
  double half_width_m;   // the domain: |x| <= half_width_m, y <= max_height_m
  double max_height_m;
  double floor_height_m;  // the deletion height: gravitational energy is measured from it
  double gravity_m_s2;
};

class BlowUpGuard {
 public:
  explicit BlowUpGuard(const BlowUpLimits& limits) : limits_(limits) {}

  // Starts a phase; with no_input the energy test applies until the next phase. W: engine::World
  // (the plane) or engine::World3 (space, where the height is z and the domain's width is taken
  // along both horizontal axes).
  template <class W>
  void start_phase(const W& world, const char* phase, bool no_input);
  // What start_phase set, for a checkpoint, and a phase resumed from one.
  struct PhaseState {
    bool energy_test = false;
    double budget_j = 0;  // J: the energy available when the phase started
    bool operator==(const PhaseState&) const = default;
  };
  PhaseState phase_state() const { return {energy_test_, budget_j_}; }
  void resume_phase(const char* phase, const PhaseState& state) {
    phase_ = phase;
    energy_test_ = state.energy_test;
    budget_j_ = state.budget_j;
  }

  // Throws SimulationBlowUp naming the phase, the step, the time and the particle (by id).
  template <class W>
  void check(const W& world) const;

  // Energy (J) available for motion: kinetic + elastic + m g (height - floor).
  template <class W>
  double available_energy_j(const W& world) const;

 private:
  BlowUpLimits limits_;
  const char* phase_ = "";
  bool energy_test_ = false;
  double budget_j_ = 0;
};

}  // namespace repose::study
