#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/temporary_file.hpp"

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
// damaged earlier one. A regular (or new) target is written beside itself (a TemporaryFile)
// and renamed into place; a target that writesThrough() is written to a private temporary
// directory and copied into it at commit time. Every temporary file goes when the object does,
// or when a signal stops the process (io/temporary_file.hpp).
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  // Calls write_to(a temporary path) for `target`; an error's message names `target`, not the
  // temporary path.
  void write(const std::string& target, const std::function<void(const std::string&)>& write_to);
  // Checks every target (checkDestination), copies the staged files into the targets written
  // through, then renames the others: a target that cannot be used fails before any of them
  // is touched.
  void commit();

 private:
  struct Entry {
    std::string target, staged;
    bool through = false;
    std::unique_ptr<TemporaryFile> reserved;  // the staged name beside a renamed target
    RemovedOnSignal registration;             // the staged file of a target written through
  };
  std::string temporaryDirectory();
  std::vector<Entry> entries_;
  std::string directory_;  // for the targets written through; created on demand
  RemovedOnSignal directory_registration_;
};

}  // namespace ssao::cli
