#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ssao {

// On-disk cache of compiled OpenCL program binaries. The key hashes the kernel source, the
// build options, the device name and the driver version, so any change rebuilds. Entries are
// written to a temporary file and renamed (atomic), and carry a checksum: a truncated or
// corrupt entry reads as a miss and is rebuilt, never fatal.
class ProgramCache {
 public:
  // `directory` empty: SSAO_KERNEL_CACHE, else $XDG_CACHE_HOME/ssao, else $HOME/.cache/ssao;
  // none of these -> caching disabled.
  explicit ProgramCache(std::string directory = "");

  static std::string key(const std::string& source, const std::string& options,
                         const std::string& device, const std::string& driver);

  std::optional<std::vector<unsigned char>> load(const std::string& key) const;
  void store(const std::string& key,
             const std::vector<unsigned char>& binary) const;  // best effort
  std::string pathFor(const std::string& key) const;
  bool enabled() const { return !directory_.empty(); }

 private:
  std::string directory_;
};

}  // namespace ssao
