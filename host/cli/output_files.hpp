#pragma once
#include <string>
#include <vector>

namespace ssao::cli {

// True when a and b name the same file (existing or not).
bool samePath(const std::string& a, const std::string& b);

// True when path exists and is neither a regular file nor a directory (a device such as
// /dev/null, a FIFO, a symbolic link): an output there is written through it, never renamed
// over it.
bool writesThrough(const std::string& path);

// True when path is (or links to) a device or a FIFO: two outputs may share it, and nothing
// is written beside it.
bool isDeviceOrFifo(const std::string& path);

// Throws ssao::Error when `path` cannot become an output: it is a directory, or (when it is
// to be renamed into place) its directory does not exist or is not writable, or (when it is
// written through) it is not writable.
void checkDestination(const std::string& path);

// Writes text to path; throws ssao::Error on failure.
void writeText(const std::string& path, const std::string& text);

// All outputs of a render are first written under temporary names, and put in place only once
// every one of them was written: a failure leaves neither a partial set of outputs nor a
// damaged earlier one. A regular (or new) target is written beside itself and renamed into
// place; a target that writesThrough() is written to a private temporary directory and copied
// into it at commit time.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  // The temporary path to write `target` to.
  std::string stage(const std::string& target);
  // Checks every target (checkDestination), copies the staged files into the targets written
  // through, then renames the others: a target that cannot be used fails before any of them
  // is touched.
  void commit();

 private:
  struct Entry {
    std::string target, staged;
    bool through = false;
  };
  std::string temporaryDirectory();
  std::vector<Entry> entries_;
  std::string directory_;  // for the targets written through; created on demand
};

}  // namespace ssao::cli
