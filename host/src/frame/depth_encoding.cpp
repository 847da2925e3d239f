#include <string>

#include "ssao/camera.hpp"
#include "ssao/error.hpp"

namespace ssao {

DepthEncoding depthEncodingNamed(const std::string& name) {
  if (name == "linear") return DepthEncoding::Linear;
  if (name == "zero_to_one") return DepthEncoding::ZeroToOne;
  if (name == "reversed_z") return DepthEncoding::ReversedZ;
  throw Error("depth encoding must be linear, zero_to_one or reversed_z, not '" + name + "'");
}

}  // namespace ssao
