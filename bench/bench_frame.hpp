#pragma once
// The bench's analytic frame (a floor with two walls and two spheres, the floor alone as its
// terrain) and the timing of the effect on it: shared by ssao_bench and ssao_sweep.
#include <map>
#include <string>
#include <vector>

#include "analytic_scene.hpp"
#include "ssao/effect.hpp"

namespace ssao::bench {

// The G-buffer of the frame at one size (the floor alone as its terrain depth); input() points
// into it.
struct BenchFrame {
  int width = 0, height = 0;
  Camera camera;
  GBuffer gbuffer;
  FrameInput input() const;
};
BenchFrame benchFrame(int width, int height);

double median(std::vector<double> v);

// Device milliseconds of the frames after the warm-up: each pass (passes with the same name in
// one frame summed first) and the frame's total, one sample per timed frame.
struct FrameSamples {
  std::vector<std::string> pass_order;  // as the first frame ran them
  std::map<std::string, std::vector<double>> passes;
  std::vector<double> totals;
};
FrameSamples timeEffect(SSAOEffect& effect, const FrameInput& frame, const SSAOSettings& settings,
                        const ConfigVars& vars, int warmup, int repeat);

}  // namespace ssao::bench
