#pragma once
// Every file the library and the CLI write is first written under a temporary name beside it
// and renamed into place, so that a reader never sees half a file. The temporary file is
// created exclusively and without following links (a planted link or file at its name is never
// written through), under a random name (unique across processes, containers and machines that
// share a directory), short enough to fit wherever the final name fits. Each is registered so
// that a process stopped by SIGINT, SIGTERM or SIGHUP removes it first.
#include <cstddef>
#include <string>

namespace ssao {

// A name beside `path` for its temporary file: "NAME.tmp-XXXXXXXXXX" with ten random
// characters, NAME cut short so that the whole stays within 255 bytes. Not created.
std::string temporaryNameFor(const std::string& path);

// Holds a path that the signal handler (removeTemporaryFiles) removes, until released.
class RemovedOnSignal {
 public:
  RemovedOnSignal() = default;
  // `directory`: removed with rmdir, after every file.
  explicit RemovedOnSignal(const std::string& path, bool directory = false);
  RemovedOnSignal(RemovedOnSignal&& other) noexcept;
  RemovedOnSignal& operator=(RemovedOnSignal&& other) noexcept;
  ~RemovedOnSignal();  // releases; removes nothing

 private:
  int slot_ = -1;  // -1: none, or every slot was taken (the destructors still remove the file)
};

// A new, empty, regular file beside `target`, open for writing. Removed by its destructor
// unless commit() renamed it into place.
class TemporaryFile {
 public:
  // Throws ssao::Error naming `target` when the file cannot be created.
  explicit TemporaryFile(const std::string& target);
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile();

  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  int fd() const { return fd_; }
  // Gives the descriptor to the caller (who closes it, e.g. through fclose).
  int releaseFd();
  // Writes all of `bytes`; throws ssao::Error naming the target with the reason.
  void write(const std::string& bytes);
  // Closes the descriptor (when still held) and renames the file onto the target; throws
  // ssao::Error naming the target, with the reason (a delayed write error such as a full disk
  // shows here).
  void commit();

 private:
  std::string target_, path_;
  int fd_ = -1;
  RemovedOnSignal registration_;
  bool committed_ = false;
};

// Writes all `size` bytes to `fd`, again after a short write or EINTR; throws ssao::Error whose
// message is the reason alone.
void writeAll(int fd, const char* data, size_t size);

// Removes every registered path: the files, then the directories. Async-signal-safe.
void removeTemporaryFiles() noexcept;

// For a program (the CLI): SIGINT, SIGTERM and SIGHUP remove the registered temporary files and
// then end the process with that signal, as if it had not been caught.
void removeTemporaryFilesOnSignals();

}  // namespace ssao
