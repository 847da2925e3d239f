// ssao::isSky (ssao/effect.hpp): the kernels' sky test of cl/sky.h, for the library's users.
#include "frame/params.hpp"
#include "ssao/effect.hpp"

namespace ssao {

bool isSky(float depth, float sky_depth) {
  return !ssao_is_surface(depth, sky_depth);
}

}  // namespace ssao
