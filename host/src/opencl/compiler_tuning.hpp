#pragma once
// Options for the LLVM that compiles OpenCL C inside this process, where the driver does so
// (PoCL), chosen per device: see compiler_tuning.cpp.
#include <string>

#include "ssao/device.hpp"

namespace ssao {

// The LLVM options for `device`: $SSAO_LLVM_OPTIONS when set ("none": no options), else the
// table's entry for the device's platform and type. Empty: leave the compiler as it is.
std::string llvmOptionsFor(const DeviceInfo& device);

// Passes `options` to the in-process LLVM before the first program is built (once per process;
// later calls must pass the same options). Returns the build-option tag that keys compiled
// programs on them (so neither PoCL's cache nor ours returns code built without them), or ""
// when there is nothing to apply. Throws ssao::Error when the options cannot be applied.
std::string applyLLVMOptions(const std::string& options);

}  // namespace ssao
