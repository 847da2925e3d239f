// The per-device compiler tuning (host/src/opencl/compiler_tuning.cpp): which devices get
// which LLVM options, and the override.
#include <gtest/gtest.h>

#include <cstdlib>

#include "opencl/compiler_tuning.hpp"

namespace ssao {
namespace {

DeviceInfo device(const char* platform, const char* type) {
  DeviceInfo d;
  d.platform = platform;
  d.type = type;
  return d;
}

class CompilerTuning : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("SSAO_LLVM_OPTIONS")) saved_ = v, had_ = true;
    unsetenv("SSAO_LLVM_OPTIONS");
  }
  void TearDown() override {
    if (had_)
      setenv("SSAO_LLVM_OPTIONS", saved_.c_str(), 1);
    else
      unsetenv("SSAO_LLVM_OPTIONS");
  }
  std::string saved_;
  bool had_ = false;
};

TEST_F(CompilerTuning, PoclOnTheCpuTurnsSlpOffOtherDevicesAreLeftAlone) {
  const std::string pocl = llvmOptionsFor(device("Portable Computing Language", "CPU"));
  EXPECT_NE(pocl.find("-slp-threshold="), std::string::npos);
  EXPECT_EQ(llvmOptionsFor(device("NVIDIA CUDA", "GPU")), "");
  EXPECT_EQ(llvmOptionsFor(device("Oclgrind", "CPU")), "");
}

TEST_F(CompilerTuning, TheEnvironmentOverridesTheTable) {
  setenv("SSAO_LLVM_OPTIONS", "none", 1);
  EXPECT_EQ(llvmOptionsFor(device("Portable Computing Language", "CPU")), "");
  setenv("SSAO_LLVM_OPTIONS", "-slp-threshold=5", 1);
  EXPECT_EQ(llvmOptionsFor(device("NVIDIA CUDA", "GPU")), "-slp-threshold=5");
}

TEST_F(CompilerTuning, NoOptionsNoTag) {
  EXPECT_EQ(applyLLVMOptions(""), "");
}

}  // namespace
}  // namespace ssao
