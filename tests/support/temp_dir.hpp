#pragma once
#include <filesystem>
#include <string>

namespace ssao::testing {

// A fresh, empty directory under the system's temporary directory, removed with everything in
// it when the object goes. Its name holds `prefix`, the running test's suite and name, the
// process id and a counter, so that tests running side by side never share one.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ssao-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace ssao::testing
