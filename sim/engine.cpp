#include "sim/engine.hpp"

#include "sim/engine_impl.hpp"
#include "sim/hertz_contact.hpp"
#include "sim/hooke_contact.hpp"

namespace crater {

namespace {
template <int Dim>
std::unique_ptr<Engine> make_dim(ContactLaw law, bool friction, const EngineConfig& c, const ParticleInit& p) {
  if (law == ContactLaw::hooke) {
    if (friction) return std::make_unique<EngineImpl<Dim, HookeContact, true>>(c, p);
    return std::make_unique<EngineImpl<Dim, HookeContact, false>>(c, p);
  }
  if (friction) return std::make_unique<EngineImpl<Dim, HertzContact, true>>(c, p);
  return std::make_unique<EngineImpl<Dim, HertzContact, false>>(c, p);
}
}  // namespace

std::unique_ptr<Engine> make_engine(int dimension, ContactLaw law, bool friction, const EngineConfig& config,
                                    const ParticleInit& particles) {
  if (dimension == 2) return make_dim<2>(law, friction, config, particles);
  return make_dim<3>(law, friction, config, particles);
}

}  // namespace crater
