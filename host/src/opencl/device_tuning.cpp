// The work-group shape: every kernel launches with the same one (PoCL compiles a work-group
// function per distinct shape). Rows of 64 suit both sides: PoCL's work-item loop runs along x
// and vectorises 16 wide (a local x below the vector width collapses it, 4-10x slower), and a
// GPU reads a row of 64 floats in two coalesced transactions. The GPU rows are a starting
// point for `scripts/gpu-bench.sh`, not a measurement.
//
// PoCL (the CPU driver) compiles kernels with the libLLVM loaded into this process. With
// LLVM 15 its SLP vectoriser runs before the work-item loops are formed: it packs pairs of
// like operations (the two sides of a GTAO slice, x/y pairs) into 2-wide vectors, and the
// work-item loop vectoriser then refuses the kernel ("instruction return type cannot be
// vectorized"), running it one work-item at a time. PoCL accepts no build option that turns
// SLP off (-fno-slp-vectorize is refused), but LLVM's own command line can: an SLP cost
// threshold no packing reaches. 512-bit work-item vectors (-force-vector-width=16) suit the
// AVX-512 CPUs PoCL runs on here. Both are passed through LLVMParseCommandLineOptions of the
// libLLVM that PoCL loaded, before its first build.
#include "opencl/device_tuning.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <vector>

#include "ssao/error.hpp"

namespace ssao {
namespace {

struct TuningRow {
  const char* platform;  // substring of the platform name
  const char* type;      // DeviceInfo::type
  DeviceTuning tuning;
};

const TuningRow kTuning[] = {
    {"Portable Computing Language", "CPU", {64, 4, "-slp-threshold=100000 -force-vector-width=16"}},
    {"NVIDIA", "GPU", {64, 2, ""}},
    {"AMD", "GPU", {64, 4, ""}},
    {"Intel", "GPU", {32, 4, ""}},
};

// "WxH" with both in [1, 1024], or an error naming the variable.
void parseLocalSize(const std::string& text, DeviceTuning* t) {
  unsigned w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w < 1 || w > 1024 || h < 1 || h > 1024)
    throw Error("SSAO_LOCAL_SIZE = '" + text + "': expected WxH, each in [1, 1024] (e.g. 64x4)");
  t->local_x = w;
  t->local_y = h;
}

// The path of the libLLVM already loaded into the process (by the driver), or "".
std::string loadedLLVM() {
  std::string found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("/libLLVM") != std::string::npos) {
          *static_cast<std::string*>(out) = name;
          return 1;
        }
        return 0;
      },
      &found);
  return found;
}

// A short, build-option-safe tag of the options (a define name).
std::string tagOf(const std::string& options) {
  unsigned h = 2166136261u;  // FNV-1a
  for (unsigned char c : options) h = (h ^ c) * 16777619u;
  std::ostringstream out;
  out << "-D SSAO_LLVM_OPTIONS=0x" << std::hex << h;
  return out.str();
}

}  // namespace

DeviceTuning tuningFor(const DeviceInfo& device) {
  DeviceTuning t;
  for (const TuningRow& row : kTuning)
    if (device.platform.find(row.platform) != std::string::npos && device.type == row.type) {
      t = row.tuning;
      break;
    }
  if (const char* env = std::getenv("SSAO_LOCAL_SIZE"); env && *env) parseLocalSize(env, &t);
  if (const char* env = std::getenv("SSAO_LLVM_OPTIONS"))
    t.llvm_options = std::string(env) == "none" ? std::string() : std::string(env);
  return t;
}

std::string applyLLVMOptions(const std::string& options) {
  if (options.empty()) return "";
  static std::mutex mutex;
  static std::string applied;
  std::lock_guard<std::mutex> lock(mutex);
  if (applied.empty()) {
    const std::string path = loadedLLVM();
    if (path.empty()) return "";  // the driver does not compile with an in-process LLVM
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
    using Parse = void (*)(int, const char* const*, const char*);
    auto parse =
        library ? reinterpret_cast<Parse>(dlsym(library, "LLVMParseCommandLineOptions")) : nullptr;
    if (!parse)
      throw Error("cannot pass LLVM options to " + path + ": no LLVMParseCommandLineOptions");
    std::vector<std::string> words{"ssao"};
    std::istringstream in(options);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    parse(static_cast<int>(argv.size()), argv.data(), nullptr);
    applied = options;
  } else if (applied != options) {
    throw Error("LLVM options '" + options + "' differ from those already applied ('" + applied +
                "'): one set per process");
  }
  return tagOf(options);
}

}  // namespace ssao
