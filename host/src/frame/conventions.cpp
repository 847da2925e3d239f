// The names of the input conventions (ssao/camera.hpp), as the CLI and the C API take them.
#include <string>

#include "ssao/camera.hpp"
#include "ssao/error.hpp"

namespace ssao {

NormalSpace normalSpaceNamed(const std::string& name, const std::string& what) {
  if (name == "world") return NormalSpace::World;
  if (name == "camera") return NormalSpace::Camera;
  throw Error(what + " must be world or camera, not '" + name + "'");
}

DepthEncoding depthEncodingNamed(const std::string& name, const std::string& what) {
  if (name == "linear") return DepthEncoding::Linear;
  if (name == "zero_to_one") return DepthEncoding::ZeroToOne;
  if (name == "reversed_z") return DepthEncoding::ReversedZ;
  throw Error(what + " must be linear, zero_to_one or reversed_z, not '" + name + "'");
}

}  // namespace ssao
