// The contact law the engine is built with: the one place that chooses it. World
// (= BasicWorld<ChosenLaw>, world.hpp), the time step functions without a law argument
// (time_step.hpp) and the explicit instantiations in the engine's .cpp files all follow it.
#pragma once

#include "engine/laws/linear_rolling_vdw.hpp"

namespace repose::engine {

using ChosenLaw = LinearRollingVdw;

}  // namespace repose::engine
