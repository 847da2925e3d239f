#include "opencl/program_cache.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/temporary_file.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

constexpr char kMagic[8] = {'S', 'S', 'A', 'O', 'B', 'I', 'N', '2'};

uint64_t fnv1a(const void* data, size_t size, uint64_t h = 0xcbf29ce484222325ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}

std::string defaultDirectory() {
  if (const char* d = std::getenv("SSAO_KERNEL_CACHE"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/ssao";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/ssao";
  return "";
}

}  // namespace

ProgramCache::ProgramCache(std::string directory)
    : directory_(directory.empty() ? defaultDirectory() : std::move(directory)) {}

std::string ProgramCache::key(const std::string& source, const std::string& options,
                              const std::string& device, const std::string& driver) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a(source.data(), source.size())));
  return "source " + std::string(hash) + " (" + std::to_string(source.size()) +
         " bytes)\noptions " + options + "\ndevice " + device + "\ndriver " + driver;
}

std::string ProgramCache::pathFor(const std::string& key) const {
  char name[17];
  std::snprintf(name, sizeof name, "%016llx",
                static_cast<unsigned long long>(fnv1a(key.data(), key.size())));
  return directory_ + "/" + name + ".bin";
}

// Layout: magic, key size (u64), key, payload size (u64), checksum of key and payload (u64),
// payload.
std::optional<std::vector<unsigned char>> ProgramCache::load(const std::string& key) const {
  if (!enabled()) return std::nullopt;
  std::ifstream in(pathFor(key), std::ios::binary);
  if (!in) return std::nullopt;
  char magic[8];
  uint64_t key_size = 0, size = 0, sum = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return std::nullopt;
  if (!in.read(reinterpret_cast<char*>(&key_size), 8) || key_size != key.size())
    return std::nullopt;
  std::string stored(key_size, '\0');
  if (!in.read(stored.data(), static_cast<std::streamsize>(key_size)) || stored != key)
    return std::nullopt;
  if (!in.read(reinterpret_cast<char*>(&size), 8) || !in.read(reinterpret_cast<char*>(&sum), 8))
    return std::nullopt;
  if (size == 0 || size > (1ULL << 30)) return std::nullopt;
  std::vector<unsigned char> payload(size);
  if (!in.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(size)))
    return std::nullopt;
  if (fnv1a(payload.data(), payload.size(), fnv1a(key.data(), key.size())) != sum)
    return std::nullopt;
  return payload;
}

void ProgramCache::store(const std::string& key, const std::vector<unsigned char>& binary) const {
  if (!enabled() || binary.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  const std::string final_path = pathFor(key);
  const uint64_t key_size = key.size(), size = binary.size();
  const uint64_t sum = fnv1a(binary.data(), binary.size(), fnv1a(key.data(), key.size()));
  std::string record(kMagic, 8);
  const auto append = [&record](const void* data, size_t bytes) {
    record.append(static_cast<const char*>(data), bytes);
  };
  append(&key_size, 8);
  append(key.data(), key_size);
  append(&size, 8);
  append(&sum, 8);
  append(binary.data(), size);
  try {
    TemporaryFile file(final_path);
    file.write(record);
    file.commit();
  } catch (const Error&) {
    // A cache that cannot be written only costs a rebuild next time.
  }
}

}  // namespace ssao
