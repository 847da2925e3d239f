#include "output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/temporary_file.hpp"
#include "ssao/error.hpp"

namespace ssao::cli {

namespace fs = std::filesystem;

namespace {

std::string reason() {
  return std::strerror(errno);
}

// Copies `from` into the existing `to` through open and write: no rename, no new file.
void copyInto(const std::string& from, const std::string& to) {
  const std::string prefix = "cannot write '" + to + "': ";
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw Error(prefix + reason());
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (out < 0) {
    const std::string why = reason();
    ::close(in);
    throw Error(prefix + why);
  }
  char buffer[1 << 16];
  std::string error;
  for (;;) {
    const ssize_t got = ::read(in, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) error = reason();
    if (got <= 0) break;
    try {
      writeAll(out, buffer, static_cast<size_t>(got));
    } catch (const Error& e) {
      error = e.what();
      break;
    }
  }
  ::close(in);
  if (::close(out) != 0 && error.empty()) error = reason();
  if (!error.empty()) throw Error(prefix + error);
}

}  // namespace

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

bool writesThrough(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return false;
  return ::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode);  // a dangling link is created
}

bool isDeviceOrFifo(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

void checkDestination(const std::string& path) {
  const std::string prefix = "cannot write '" + path + "': ";
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw Error(prefix + "it is a directory");
  if (writesThrough(path)) {
    if (::access(path.c_str(), W_OK) != 0) throw Error(prefix + reason());
    return;
  }
  // Renamed into place: the temporary file is written beside the target.
  std::string directory = fs::path(path).parent_path().string();
  if (directory.empty()) directory = ".";
  if (::stat(directory.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error(prefix + "no directory '" + directory + "'");
  if (::access(directory.c_str(), W_OK) != 0)
    throw Error(prefix + "directory '" + directory + "' is not writable");
}

void writeText(const std::string& path, const std::string& text) {
  try {
    TemporaryFile file(path);
    file.write(text);
    file.commit();
  } catch (const Error& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
}

StagedOutputs::~StagedOutputs() {
  for (const Entry& e : entries_)
    if (e.through) std::remove(e.staged.c_str());
  entries_.clear();  // the reserved names of the others go with their TemporaryFile
  if (!directory_.empty()) ::rmdir(directory_.c_str());
}

std::string StagedOutputs::temporaryDirectory() {
  if (directory_.empty()) {
    std::error_code ec;
    std::string pattern = (fs::temp_directory_path(ec) / "ssao-XXXXXX").string();
    if (ec || ::mkdtemp(pattern.data()) == nullptr)
      throw Error("cannot create a temporary directory: " + (ec ? ec.message() : reason()));
    directory_ = pattern;
    directory_registration_ = RemovedOnSignal(directory_, true);
  }
  return directory_;
}

void StagedOutputs::write(const std::string& target,
                          const std::function<void(const std::string&)>& write_to) {
  Entry e;
  e.target = target;
  e.through = writesThrough(target);
  if (e.through) {
    // A private directory: any short name will do, and the extension keeps it recognisable.
    const std::string extension = fs::path(target).extension().string();
    e.staged = temporaryDirectory() + "/" + std::to_string(entries_.size()) +
               (extension.size() <= 16 ? extension : "");
    e.registration = RemovedOnSignal(e.staged);
  } else {
    // The name is reserved by creating the file; the writer replaces it with a rename.
    try {
      e.reserved = std::make_unique<TemporaryFile>(target);
    } catch (const Error& error) {
      throw Error("cannot write '" + target + "': " + error.what());
    }
    e.staged = e.reserved->path();
  }
  entries_.push_back(std::move(e));
  const std::string& staged = entries_.back().staged;
  try {
    write_to(staged);
  } catch (const std::exception& error) {
    std::string message = error.what();
    for (size_t at = message.find(staged); at != std::string::npos;
         at = message.find(staged, at + target.size()))
      message.replace(at, staged.size(), target);
    throw Error(oneLine(message));
  }
}

void StagedOutputs::commit() {
  for (const Entry& e : entries_) checkDestination(e.target);
  // Writing through first: when one fails, nothing has been renamed into place yet.
  for (const Entry& e : entries_)
    if (e.through) copyInto(e.staged, e.target);
  for (const Entry& e : entries_) {
    if (e.through) continue;
    try {
      e.reserved->commit();
    } catch (const Error& error) {
      throw Error("cannot move the output into place at '" + e.target + "': " + error.what());
    }
  }
  for (const Entry& e : entries_)
    if (e.through) std::remove(e.staged.c_str());
  entries_.clear();
}

}  // namespace ssao::cli
