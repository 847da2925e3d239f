// The per-device tuning (host/src/opencl/device_tuning.cpp): which devices get which work-group
// shape and LLVM options, and the environment's overrides.
#include <gtest/gtest.h>

#include <cstdlib>

#include "opencl/device_tuning.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

DeviceInfo device(const char* platform, const char* type) {
  DeviceInfo d;
  d.platform = platform;
  d.type = type;
  return d;
}

class DeviceTuningTable : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kVariables) {
      if (const char* v = std::getenv(name)) saved_.emplace_back(name, v);
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (const char* name : kVariables) unsetenv(name);
    for (const auto& [name, value] : saved_) setenv(name.c_str(), value.c_str(), 1);
  }
  static constexpr const char* kVariables[] = {"SSAO_LLVM_OPTIONS", "SSAO_LOCAL_SIZE"};
  std::vector<std::pair<std::string, std::string>> saved_;
};

TEST_F(DeviceTuningTable, PoclOnTheCpuTurnsSlpOffOtherDevicesAreLeftAlone) {
  const DeviceTuning pocl = tuningFor(device("Portable Computing Language", "CPU"));
  EXPECT_NE(pocl.llvm_options.find("-slp-threshold="), std::string::npos);
  EXPECT_EQ(pocl.local_x % 16, 0u) << "PoCL's work-item loop needs rows of whole vectors";
  EXPECT_EQ(tuningFor(device("NVIDIA CUDA", "GPU")).llvm_options, "");
  EXPECT_EQ(tuningFor(device("Oclgrind", "CPU")).llvm_options, "");
}

TEST_F(DeviceTuningTable, UnknownDevicesGetTheDefaults) {
  const DeviceTuning t = tuningFor(device("Some Vendor", "ACCELERATOR"));
  const DeviceTuning defaults;
  EXPECT_EQ(t.local_x, defaults.local_x);
  EXPECT_EQ(t.local_y, defaults.local_y);
  EXPECT_EQ(t.llvm_options, "");
}

TEST_F(DeviceTuningTable, TheEnvironmentOverridesTheTable) {
  setenv("SSAO_LLVM_OPTIONS", "none", 1);
  EXPECT_EQ(tuningFor(device("Portable Computing Language", "CPU")).llvm_options, "");
  setenv("SSAO_LLVM_OPTIONS", "-slp-threshold=5", 1);
  EXPECT_EQ(tuningFor(device("NVIDIA CUDA", "GPU")).llvm_options, "-slp-threshold=5");
  setenv("SSAO_LOCAL_SIZE", "32x8", 1);
  const DeviceTuning t = tuningFor(device("NVIDIA CUDA", "GPU"));
  EXPECT_EQ(t.local_x, 32u);
  EXPECT_EQ(t.local_y, 8u);
}

TEST_F(DeviceTuningTable, AMalformedLocalSizeIsAnErrorNamingTheVariable) {
  for (const char* bad : {"64", "64x", "x4", "0x4", "64x0", "2000x1", "64x4x1", "64*4", "-8x4"}) {
    setenv("SSAO_LOCAL_SIZE", bad, 1);
    try {
      tuningFor(device("NVIDIA CUDA", "GPU"));
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("SSAO_LOCAL_SIZE"), std::string::npos) << e.what();
    }
  }
}

TEST_F(DeviceTuningTable, NoOptionsNoTag) {
  EXPECT_EQ(applyLLVMOptions(""), "");
}

}  // namespace
}  // namespace ssao
