#include "bench_frame.hpp"

#include <algorithm>

namespace ssao::bench {
namespace {

// A floor with two walls and two spheres; with floor_only, the floor alone (as "terrain").
testing::AnalyticScene benchScene(bool floor_only) {
  using namespace ssao::testing;
  AnalyticScene scene;
  scene.planes.push_back({{0, 0, 0}, {0, 1, 0}});  // floor
  if (floor_only) return scene;
  scene.planes.push_back({{0, 0, -4}, {0, 0, 1}, {0, 0, 0, 0}});  // back wall
  scene.planes.push_back({{-3, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}});  // side wall
  scene.spheres.push_back({{0, 1, 0}, 1.0f});
  scene.spheres.push_back({{2, 0.5f, 1}, 0.5f});
  return scene;
}

}  // namespace

BenchFrame benchFrame(int width, int height) {
  BenchFrame f;
  f.width = width;
  f.height = height;
  f.camera = testing::lookAt({2.5f, 2.5f, 6.0f}, {0, 0.8f, 0}, 70.0f);
  f.gbuffer = testing::renderGBuffer(benchScene(false), f.camera, width, height);
  f.gbuffer.terrain_depth = testing::renderGBuffer(benchScene(true), f.camera, width, height).depth;
  return f;
}

FrameInput BenchFrame::input() const {
  return gbuffer.view(camera);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

FrameSamples timeEffect(SSAOEffect& effect, const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars, int warmup, int repeat) {
  FrameSamples s;
  for (int i = 0; i < warmup + repeat; ++i) {
    effect.RenderSSAOEffect(frame, settings, vars);
    effect.BlurSSAO(settings);
    std::map<std::string, double> frame_ms;
    double total = 0.0;
    for (const auto& t : effect.timings()) {
      if (!frame_ms.count(t.name) && i == 0) s.pass_order.push_back(t.name);
      frame_ms[t.name] += t.device_ms;
      total += t.device_ms;
    }
    if (i < warmup) continue;
    for (const auto& [name, ms] : frame_ms) s.passes[name].push_back(ms);
    s.totals.push_back(total);
  }
  return s;
}

}  // namespace ssao::bench
