// The 2D engines (engine_of_dimension.hpp).
#include "sim/engine_of_dimension.hpp"

namespace crater {
template std::unique_ptr<Engine> make_engine_of_dimension<2>(ContactLaw, bool, const EngineConfig&, const ParticleInit&);
}  // namespace crater
