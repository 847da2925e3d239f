// PoCL (the CPU driver) compiles kernels with the libLLVM loaded into this process. With
// LLVM 15 its SLP vectoriser runs before the work-item loops are formed: it packs pairs of
// like operations (the two sides of a GTAO slice, x/y pairs) into 2-wide vectors, and the
// work-item loop vectoriser then refuses the kernel ("instruction return type cannot be
// vectorized"), running it one work-item at a time. PoCL accepts no build option that turns
// SLP off (-fno-slp-vectorize is refused), but LLVM's own command line can: an SLP cost
// threshold no packing reaches. 512-bit work-item vectors (-force-vector-width=16) suit the
// AVX-512 CPUs PoCL runs on here. Both are passed through LLVMParseCommandLineOptions of the
// libLLVM that PoCL loaded, before its first build.
#include "opencl/compiler_tuning.hpp"

#include <dlfcn.h>
#include <link.h>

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
  const char* llvm_options;
};

const TuningRow kTuning[] = {
    {"Portable Computing Language", "CPU", "-slp-threshold=100000 -force-vector-width=16"},
};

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

std::string llvmOptionsFor(const DeviceInfo& device) {
  if (const char* env = std::getenv("SSAO_LLVM_OPTIONS")) {
    const std::string value = env;
    return value == "none" ? std::string() : value;
  }
  for (const TuningRow& row : kTuning)
    if (device.platform.find(row.platform) != std::string::npos && device.type == row.type)
      return row.llvm_options;
  return "";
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
