// `ssao scene SCENE.json -o OUT.exr`: placeholder until the scene renderer lands.
#include "commands.hpp"

namespace ssao::cli {
int sceneCommand(const Args&) { throw UsageError("scene: not implemented yet"); }
}  // namespace ssao::cli
