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

// A number of 1 to 4 digits in [1, 1024], or 0.
unsigned sideOf(const std::string& digits) {
  if (digits.empty() || digits.size() > 4 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  const unsigned side = static_cast<unsigned>(std::stoul(digits));
  return side <= 1024 ? side : 0;
}

// "WxH" with both in [1, 1024], or an error naming the variable.
void parseLocalSize(const std::string& text, DeviceTuning* t) {
  const size_t x = text.find_first_of("xX");
  const unsigned w = x == std::string::npos ? 0 : sideOf(text.substr(0, x));
  const unsigned h = x == std::string::npos ? 0 : sideOf(text.substr(x + 1));
  if (w == 0 || h == 0)
    throw Error("SSAO_LOCAL_SIZE = '" + text + "': expected WxH, each in [1, 1024] (e.g. 64x4)");
  t->local_x = w;
  t->local_y = h;
}

// The LLVM options SSAO_LLVM_OPTIONS may set: those that steer PoCL's vectorisers and
// unrolling. LLVM's own parser would print its help and exit for -help, and exit or go on
// silently for an unknown or malformed option; so each word is checked here first.
enum class OptionValue { Integer, Count, Flag };
struct LLVMOption {
  const char* name;
  OptionValue value;
};
const LLVMOption kLLVMOptions[] = {
    {"slp-threshold", OptionValue::Integer},
    {"inline-threshold", OptionValue::Integer},
    {"force-vector-width", OptionValue::Count},
    {"force-vector-interleave", OptionValue::Count},
    {"slp-max-vf", OptionValue::Count},
    {"unroll-threshold", OptionValue::Count},
    {"unroll-count", OptionValue::Count},
    {"vectorize-loops", OptionValue::Flag},
    {"vectorize-slp", OptionValue::Flag},
    {"slp-vectorize-hor", OptionValue::Flag},
    {"enable-interleaved-mem-accesses", OptionValue::Flag},
    {"vectorizer-maximize-bandwidth", OptionValue::Flag},
};

bool validValue(OptionValue kind, const std::string& v, bool has_value) {
  if (kind == OptionValue::Flag)
    return !has_value || v == "true" || v == "false" || v == "1" || v == "0";
  const size_t first = kind == OptionValue::Integer && !v.empty() && v[0] == '-' ? 1 : 0;
  return has_value && v.size() > first && v.size() - first <= 9 &&
         v.find_first_not_of("0123456789", first) == std::string::npos;
}

std::string knownLLVMOptions() {
  std::string names;
  for (const LLVMOption& o : kLLVMOptions)
    names += (names.empty() ? "-" : ", -") + std::string(o.name) +
             (o.value == OptionValue::Flag ? "[=true|false]" : "=N");
  return names;
}

// Each word -NAME=VALUE (or --NAME=VALUE; -NAME alone for a flag) of the table above.
void checkLLVMOptions(const std::string& text) {
  const std::string prefix = "SSAO_LLVM_OPTIONS = '" + text + "': ";
  std::istringstream in(text);
  for (std::string word; in >> word;) {
    const size_t dashes = word.compare(0, 2, "--") == 0 ? 2 : word.compare(0, 1, "-") == 0;
    const size_t eq = word.find('=');
    const std::string name = word.substr(dashes, eq == std::string::npos ? eq : eq - dashes);
    const LLVMOption* option = nullptr;
    for (const LLVMOption& o : kLLVMOptions)
      if (dashes > 0 && name == o.name) option = &o;
    if (option == nullptr)
      throw Error(prefix + "unknown option '" + word + "' (known: " + knownLLVMOptions() +
                  "; or 'none')");
    const std::string value = eq == std::string::npos ? "" : word.substr(eq + 1);
    if (!validValue(option->value, value, eq != std::string::npos))
      throw Error(prefix + "'" + word + "' needs " +
                  (option->value == OptionValue::Flag    ? "true or false"
                   : option->value == OptionValue::Count ? "a count (0 to 999999999)"
                                                         : "an integer (-999999999 to 999999999)"));
  }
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
  if (const char* env = std::getenv("SSAO_LLVM_OPTIONS")) {
    const std::string options = env;
    if (options != "none") checkLLVMOptions(options);
    t.llvm_options = options == "none" ? std::string() : options;
  }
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
