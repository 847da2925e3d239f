#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bytes.hpp"
#include "cl_test_env.hpp"
#include "opencl/program_cache.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using testing::readBytes;
using testing::TempDir;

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
    device.state().program("blur", "-D TAPS=3");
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
    EXPECT_NO_THROW(device.state().program("blur", "-D TAPS=3"));
    cl::Kernel k(device.state().program("blur", "-D TAPS=3"), "ssao_blur");  // usable
  }
  EXPECT_EQ(fs::file_size(entries[0]), good_size);  // rewritten with the rebuilt binary
  ::unsetenv("SSAO_KERNEL_CACHE");
}

TEST(ProgramCache, EntryUnderAnotherKeysNameIsAMiss) {
  TempDir dir;
  const ProgramCache cache(dir.str());
  const std::vector<unsigned char> a = {1, 2, 3}, b = {4, 5, 6, 7};
  cache.store("a", a);
  cache.store("b", b);
  fs::rename(cache.pathFor("a"), dir.str() + "/a");
  fs::rename(cache.pathFor("b"), cache.pathFor("a"));
  fs::rename(dir.str() + "/a", cache.pathFor("b"));
  EXPECT_FALSE(cache.load("a").has_value());
  EXPECT_FALSE(cache.load("b").has_value());
  cache.store("a", a);
  EXPECT_EQ(cache.load("a").value(), a);
}

// The key an entry records: magic, u64 key size, key.
std::string storedKey(const fs::path& entry) {
  std::ifstream in(entry, std::ios::binary);
  char magic[8];
  uint64_t size = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&size), 8);
  std::string key(size, '\0');
  in.read(key.data(), static_cast<std::streamsize>(size));
  return in ? key : "";
}

class DeviceCache : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("SSAO_KERNEL_CACHE", dir_.str().c_str(), 1);
    // One entry for blur, then one for normals.
    Device device;
    device.state().program("blur", "-D TAPS=3");
    blur_ = onlyEntry();
    device.state().program("normals");
    for (const auto& e : fs::directory_iterator(dir_.str()))
      if (e.path() != blur_) normals_ = e.path();
  }
  void TearDown() override { ::unsetenv("SSAO_KERNEL_CACHE"); }

  fs::path onlyEntry() const {
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir_.str())) entries.push_back(e.path());
    EXPECT_EQ(entries.size(), 1u);
    return entries.empty() ? fs::path() : entries[0];
  }
  // Both kernels can be created, in a fresh device (no in-process memo).
  static void expectUsable() {
    Device device;
    EXPECT_NO_THROW(cl::Kernel(device.state().program("blur", "-D TAPS=3"), "ssao_blur"));
    EXPECT_NO_THROW(cl::Kernel(device.state().program("normals"), "ssao_normals"));
  }

  TempDir dir_;
  fs::path blur_, normals_;
};

// Two valid entries swapped, each under the other's name: both are rebuilt, and the rebuilt
// entries are then used as they are.
TEST_F(DeviceCache, SwappedEntriesAreRebuilt) {
  ASSERT_FALSE(normals_.empty());
  const std::string blur = readBytes(blur_), normals = readBytes(normals_);
  fs::rename(blur_, dir_.str() + "/swap");
  fs::rename(normals_, blur_);
  fs::rename(dir_.str() + "/swap", normals_);
  expectUsable();
  EXPECT_NE(readBytes(blur_), normals);  // rewritten
  EXPECT_NE(readBytes(normals_), blur);
  const auto written = fs::last_write_time(blur_);
  expectUsable();
  EXPECT_EQ(fs::last_write_time(blur_), written);  // a hit now: not rewritten again
}

// An entry with the right key whose binary is another program's (its kernels are not the
// source's): the kernel cannot be created from it, so it is rebuilt from source.
TEST_F(DeviceCache, EntryWithAnotherProgramsBinaryIsRebuilt) {
  ASSERT_FALSE(normals_.empty());
  const ProgramCache cache(dir_.str());
  const std::string blur_key = storedKey(blur_), normals_key = storedKey(normals_);
  ASSERT_FALSE(blur_key.empty());
  const auto normals_binary = cache.load(normals_key);
  ASSERT_TRUE(normals_binary.has_value());
  cache.store(blur_key, *normals_binary);
  ASSERT_EQ(cache.load(blur_key).value(), *normals_binary);
  expectUsable();
  EXPECT_NE(cache.load(blur_key).value(), *normals_binary);  // rewritten from source
}

}  // namespace
}  // namespace ssao
