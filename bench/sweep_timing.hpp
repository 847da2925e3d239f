#pragma once
// Device time of one configuration on the bench frame: each pass and the frame's total, median,
// min and max over the timed frames, with each pass's roofline bound.
#include "bench_frame.hpp"
#include "roofline.hpp"
#include "sweep_result.hpp"

namespace ssao::bench {

// `effect` has the frame's size.
ConfigResult timeConfig(SSAOEffect& effect, const BenchFrame& frame, const SweepConfig& config,
                        int warmup, int repeat, const Roofline& roofline);

}  // namespace ssao::bench
