#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ssao {

// On-disk cache of compiled OpenCL program binaries. The key names what a binary is built
// from: the kernel source (its hash and size), the build options, the device name and the
// driver version, so any change rebuilds. The file is named by a hash of the key and the entry
// records the whole key: an entry under another key's name (copied, swapped, a hash collision)
// reads as a miss. Entries are written to a temporary file and renamed (atomic), and carry a
// checksum: a truncated or corrupt entry reads as a miss and is rebuilt, never fatal.
class ProgramCache {
 public:
  // `directory` empty: SSAO_KERNEL_CACHE, else $XDG_CACHE_HOME/ssao, else $HOME/.cache/ssao;
  // none of these -> caching disabled.
  explicit ProgramCache(std::string directory = "");

  static std::string key(const std::string& source, const std::string& options,
                         const std::string& device, const std::string& driver);

  // The binary stored under exactly this key, if any.
  std::optional<std::vector<unsigned char>> load(const std::string& key) const;
  void store(const std::string& key,
             const std::vector<unsigned char>& binary) const;  // best effort
  std::string pathFor(const std::string& key) const;
  bool enabled() const { return !directory_.empty(); }

 private:
  std::string directory_;
};

}  // namespace ssao
