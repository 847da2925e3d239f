#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cl_test_env.hpp"
#include "opencl/program_cache.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("ssao_cache_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

TEST(ProgramCache, KeyChangesWithEveryPart) {
  const std::string k = ProgramCache::key("src", "-O", "dev", "drv");
  EXPECT_NE(k, ProgramCache::key("src2", "-O", "dev", "drv"));
  EXPECT_NE(k, ProgramCache::key("src", "-O2", "dev", "drv"));
  EXPECT_NE(k, ProgramCache::key("src", "-O", "dev2", "drv"));
  EXPECT_NE(k, ProgramCache::key("src", "-O", "dev", "drv2"));
  EXPECT_NE(ProgramCache::key("ab", "c", "", ""), ProgramCache::key("a", "bc", "", ""));
}

TEST(ProgramCache, RoundTripAndCorruptionIsAMiss) {
  TempDir dir;
  const ProgramCache cache(dir.str());
  const std::vector<unsigned char> blob = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  cache.store("k", blob);
  ASSERT_EQ(cache.load("k").value(), blob);
  EXPECT_FALSE(cache.load("missing").has_value());
  {  // flip one payload byte: the checksum must catch it
    std::fstream f(cache.pathFor("k"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-2, std::ios::end);
    f.put('\x7f');
  }
  EXPECT_FALSE(cache.load("k").has_value());
  fs::resize_file(cache.pathFor("k"), 10);  // truncated
  EXPECT_FALSE(cache.load("k").has_value());
  for (const auto& e : fs::directory_iterator(dir.str()))  // no temporary files left behind
    EXPECT_EQ(e.path().extension(), ".bin") << e.path();
}

TEST(ProgramCache, DeviceRebuildsFromACorruptEntry) {
  TempDir dir;
  ::setenv("SSAO_KERNEL_CACHE", dir.str().c_str(), 1);
  {
    Device device;
    device.program("blur", "-D TAPS=3");
  }
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir.str())) entries.push_back(e.path());
  ASSERT_EQ(entries.size(), 1u);
  const auto good_size = fs::file_size(entries[0]);
  {  // garbage with a valid header would still fail the checksum; write pure garbage
    std::ofstream f(entries[0], std::ios::binary | std::ios::trunc);
    f << "SSAOBIN1 this is not a program binary";
  }
  {
    Device device;
    EXPECT_NO_THROW(device.program("blur", "-D TAPS=3"));
    cl::Kernel k(device.program("blur", "-D TAPS=3"), "ssao_blur");  // usable
  }
  EXPECT_EQ(fs::file_size(entries[0]), good_size);  // rewritten with the rebuilt binary
  ::unsetenv("SSAO_KERNEL_CACHE");
}

}  // namespace
}  // namespace ssao
