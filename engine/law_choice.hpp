// The contact laws the engine is built with, and the one place that maps a world's
// ContactModelDef::law to its class. World (world.hpp) holds a BasicWorld of the chosen law, the
// time step functions without a law argument (time_step.hpp) ask with_contact_law, and the
// explicit instantiations in the engine's .cpp files follow EngineLaws. Adding a law: its own
// files in engine/laws/, a ContactLawKind, and one line in each of the two lists below.
#pragma once

#include <tuple>
#include <utility>

#include "engine/definitions.hpp"
#include "engine/laws/hertz_mindlin.hpp"
#include "engine/laws/linear_rolling_vdw.hpp"

namespace repose::engine {

// Every law, in ContactLawKind order.
using EngineLaws = std::tuple<LinearRollingVdw, HertzMindlin>;

// Calls f(law) with the law of def (a LinearRollingVdw, a HertzMindlin, ...), constructed from def.
template <class F>
decltype(auto) with_contact_law(const WorldDef& def, F&& f) {
  switch (def.contact.law) {
    case ContactLawKind::hertz_mindlin:
      return std::forward<F>(f)(HertzMindlin(def));
    case ContactLawKind::linear:
      break;
  }
  return std::forward<F>(f)(LinearRollingVdw(def));
}

}  // namespace repose::engine
