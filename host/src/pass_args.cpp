#include "ssao/pass_args.hpp"

namespace ssao {

ScreenArgs screenArgs(const Camera& camera, int width, int height, float sky_depth) {
  ScreenArgs s;
  s.width = width;
  s.height = height;
  s.scale = screenScale(camera, width, height);
  s.ortho = camera.projection == Camera::Projection::Orthographic;
  s.sky_depth = sky_depth;
  return s;
}

ScreenArgs halfScreen(const ScreenArgs& full) {
  ScreenArgs half = full;
  half.width = (full.width + 1) / 2;
  half.height = (full.height + 1) / 2;
  return half;
}

RaycastArgs raycastArgs(const SSAOSettings& st, const RayMarch& march, unsigned int seed) {
  return {st.Radius,
          st.DepthRange,
          st.RadiusExpandStart,
          st.RadiusExpandCoef,
          st.Brightness,
          st.Contrast,
          march,
          seed};
}

DetailArgs detailArgs(const SSAOSettings& st, const RayMarch& march, unsigned int seed) {
  // A seed of its own, so the detail rays are not rotated like the base pass's.
  const RaycastArgs rays = {st.DetailRadius,
                            st.DetailDepthRange,
                            st.DetailRadiusExpandStart,
                            st.DetailRadiusExpandCoef,
                            1.0f,
                            1.0f,
                            march,
                            seed ^ 0x9e3779b9u};
  return {rays, st.DetailStrength, st.DetailFadeOut};
}

BlurArgs blurArgs(const SSAOSettings& st) {
  return {st.BlurTapCount, st.BlurStrength, st.BlurDepthSensitivity};
}

}  // namespace ssao
