#pragma once
// make_engine_of_dimension's body, included by engine_2d.cpp and engine_3d.cpp.
#include "sim/engine_impl.hpp"
#include "sim/engine_instances.hpp"
#include "sim/full_step_dashpot.hpp"
#include "sim/hertz_contact.hpp"
#include "sim/hooke_contact.hpp"

namespace crater {

template <int Dim, class Law>
std::unique_ptr<Engine> make_engine_with_law(bool friction, const EngineConfig& c, const ParticleInit& p) {
  if (friction) return std::make_unique<EngineImpl<Dim, Law, true>>(c, p);
  return std::make_unique<EngineImpl<Dim, Law, false>>(c, p);
}

template <int Dim>
std::unique_ptr<Engine> make_engine_of_dimension(ContactLaw law, bool friction, const EngineConfig& c,
                                                 const ParticleInit& p) {
  if (law == ContactLaw::hooke)
    return c.full_step_dashpot ? make_engine_with_law<Dim, FullStepDashpot<HookeContact>>(friction, c, p)
                               : make_engine_with_law<Dim, HookeContact>(friction, c, p);
  return c.full_step_dashpot ? make_engine_with_law<Dim, FullStepDashpot<HertzContact>>(friction, c, p)
                             : make_engine_with_law<Dim, HertzContact>(friction, c, p);
}

}  // namespace crater
