#pragma once
// How the effect is compiled and launched on each device: a table keyed on the platform and the
// device type, with defaults, and environment overrides. See device_tuning.cpp.
#include <string>

#include "ssao/device.hpp"

namespace ssao {

// The table's first row matching `device` (platform substring and type), else the defaults;
// then the overrides: $SSAO_LOCAL_SIZE ("WxH": the work-group shape) and $SSAO_LLVM_OPTIONS
// ("none": no options). Throws ssao::Error naming the variable when an override is malformed.
DeviceTuning tuningFor(const DeviceInfo& device);

// Passes `options` to the in-process LLVM before the first program is built (once per process;
// later calls must pass the same options). Returns the build-option tag that keys compiled
// programs on them (so neither PoCL's cache nor ours returns code built without them), or ""
// when there is nothing to apply. Throws ssao::Error when the options cannot be applied.
std::string applyLLVMOptions(const std::string& options);

}  // namespace ssao
