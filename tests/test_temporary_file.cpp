// The temporary files every output goes through (io/temporary_file.hpp): names that fit beside
// any name and differ on each call, exclusive creation, removal unless committed, and the
// signal handler's removal of what is registered.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "bytes.hpp"
#include "io/temporary_file.hpp"
#include "ssao/error.hpp"
#include "temp_dir.hpp"

namespace ssao {
namespace {

namespace fs = std::filesystem;
using testing::readBytes;
using testing::TempDir;

TEST(TemporaryFile, NamesFitBesideAnyNameAndDiffer) {
  for (const size_t length : {1u, 100u, 240u, 250u, 255u}) {
    const std::string target = "/some/dir/" + std::string(length, 'n');
    std::set<std::string> names;
    for (int i = 0; i < 50; ++i) {
      const std::string name = temporaryNameFor(target);
      EXPECT_EQ(name.rfind("/some/dir/", 0), 0u) << name;
      EXPECT_LE(fs::path(name).filename().string().size(), 255u) << length;
      EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << "names hold the pid";
      names.insert(name);
    }
    EXPECT_EQ(names.size(), 50u) << length;
  }
  // A name is never cut inside a UTF-8 character: "a" and 127 two-byte "é".
  std::string accents = "a";
  for (int i = 0; i < 127; ++i) accents += "\xc3\xa9";
  const std::string wide = temporaryNameFor(accents);
  const std::string kept = wide.substr(0, wide.find(".tmp-"));
  EXPECT_LE(wide.size(), 255u);
  EXPECT_EQ((kept.size() - 1) % 2, 0u) << "cut inside a character";
}

TEST(TemporaryFile, IsANewRegularFileRemovedUnlessCommitted) {
  TempDir dir;
  const std::string target = (dir / "out.bin").string();
  std::string first;
  {
    TemporaryFile a(target), b(target);
    EXPECT_NE(a.path(), b.path());
    struct stat st {};
    ASSERT_EQ(::lstat(a.path().c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    first = a.path();
  }
  EXPECT_FALSE(fs::exists(first)) << "an uncommitted temporary file stayed";
  {
    TemporaryFile file(target);
    file.write("bytes");
    file.commit();
  }
  EXPECT_EQ(readBytes(target), "bytes");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(TemporaryFile, AnUnwritableDirectoryIsAnError) {
  EXPECT_THROW(TemporaryFile("/nonexistent-directory/out.exr"), Error);
}

// What SIGINT, SIGTERM and SIGHUP run: every registered file, then directory, goes.
TEST(TemporaryFile, TheSignalPathRemovesRegisteredFilesAndDirectories) {
  TempDir dir;
  const fs::path inner = dir / "private";
  fs::create_directories(inner);
  TemporaryFile file((dir / "out.exr").string());
  RemovedOnSignal staged((inner / "0.png").string()), directory(inner.string(), true);
  testing::writeBytes(inner / "0.png", "png");
  removeTemporaryFiles();
  EXPECT_FALSE(fs::exists(file.path()));
  EXPECT_FALSE(fs::exists(inner));
}

}  // namespace
}  // namespace ssao
