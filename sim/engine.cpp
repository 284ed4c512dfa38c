#include "sim/engine.hpp"

#include "sim/engine_instances.hpp"

namespace crater {

std::unique_ptr<Engine> make_engine(int dimension, ContactLaw law, bool friction, const EngineConfig& config,
                                    const ParticleInit& particles) {
  if (dimension == 2) return make_engine_of_dimension<2>(law, friction, config, particles);
  return make_engine_of_dimension<3>(law, friction, config, particles);
}

}  // namespace crater
