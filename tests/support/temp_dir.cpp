#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <system_error>

namespace ssao::testing {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& prefix) {
  static std::atomic<unsigned> counter{0};
  std::string name = prefix;
  if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    name += "-" + std::string(info->test_suite_name()) + "-" + info->name();
  }
  std::replace(name.begin(), name.end(), '/', '_');  // parameterized tests' names have slashes
  path_ = fs::temp_directory_path() /
          (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace ssao::testing
