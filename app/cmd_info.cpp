#include <cstdio>

#include "app/command.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater {

int cmd_info(const std::vector<std::string>& args) {
  if (args.size() != 1) throw InputError("expected one scene file: crater info SCENE.toml");
  Scene scene = load_scene(args[0]);
  DerivedParameters p = derive_parameters(scene);
  std::fputs(describe(scene, p).c_str(), stdout);
  return kExitOk;
}

}  // namespace crater
