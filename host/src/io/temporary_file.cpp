#include "io/temporary_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/random.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <random>

#include "ssao/error.hpp"

namespace ssao {
namespace {

constexpr size_t kNameMax = 255;  // bytes in one path component (NAME_MAX on Linux)
constexpr char kMarker[] = ".tmp-";
constexpr size_t kRandomChars = 10;  // 36^10: about 52 bits

// The registry the signal handler reads: fixed storage and atomics only, nothing that
// allocates or locks. A slot is free (0), being filled or emptied (1), or holds a path (2).
struct Slot {
  std::atomic<int> state{0};
  bool directory = false;
  char path[PATH_MAX];
};
constexpr int kSlots = 64;  // a sequence holds a few per frame in flight
Slot g_slots[kSlots];

int takeSlot(const std::string& path, bool directory) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int free = 0;
    if (!g_slots[i].state.compare_exchange_strong(free, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].directory = directory;
    g_slots[i].state.store(2);
    return i;
  }
  return -1;
}

void releaseSlot(int slot) {
  if (slot < 0) return;
  g_slots[slot].state.store(1);
  g_slots[slot].state.store(0);
}

void randomCharacters(char* out, size_t n) {
  static const char kAlphabet[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  unsigned char bytes[kRandomChars];
  if (::getrandom(bytes, n, 0) != static_cast<ssize_t>(n)) {
    std::random_device device;
    for (size_t i = 0; i < n; ++i) bytes[i] = static_cast<unsigned char>(device());
  }
  // Slightly uneven (256 is no multiple of 36); uniqueness rests on O_EXCL, not on this.
  for (size_t i = 0; i < n; ++i) out[i] = kAlphabet[bytes[i] % 36];
}

std::string reason() {
  return std::strerror(errno);
}

void onSignal(int signal) {
  removeTemporaryFiles();
  std::signal(signal, SIG_DFL);
  std::raise(signal);  // delivered when the handler returns: the default action ends the process
}

}  // namespace

std::string temporaryNameFor(const std::string& path) {
  const size_t slash = path.rfind('/');
  const size_t name_at = slash == std::string::npos ? 0 : slash + 1;
  const size_t room = kNameMax - (sizeof(kMarker) - 1) - kRandomChars;
  size_t keep = std::min(path.size() - name_at, room);
  // Not in the middle of a UTF-8 sequence.
  while (keep > 0 && keep < path.size() - name_at &&
         (static_cast<unsigned char>(path[name_at + keep]) & 0xC0) == 0x80)
    --keep;
  char random[kRandomChars];
  randomCharacters(random, kRandomChars);
  return path.substr(0, name_at + keep) + kMarker + std::string(random, kRandomChars);
}

RemovedOnSignal::RemovedOnSignal(const std::string& path, bool directory)
    : slot_(takeSlot(path, directory)) {}

RemovedOnSignal::RemovedOnSignal(RemovedOnSignal&& other) noexcept : slot_(other.slot_) {
  other.slot_ = -1;
}

RemovedOnSignal& RemovedOnSignal::operator=(RemovedOnSignal&& other) noexcept {
  if (this != &other) {
    releaseSlot(slot_);
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

RemovedOnSignal::~RemovedOnSignal() {
  releaseSlot(slot_);
}

TemporaryFile::TemporaryFile(const std::string& target) : target_(target) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    path_ = temporaryNameFor(target);
    // Registered before it exists, so that no signal finds it created but unknown.
    registration_ = RemovedOnSignal(path_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EEXIST) break;
  }
  const std::string why = reason();
  registration_ = RemovedOnSignal();
  throw Error(why);
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(path_.c_str());
}

int TemporaryFile::releaseFd() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void writeAll(int fd, const char* data, size_t size) {
  for (size_t done = 0; done < size;) {
    const ssize_t put = ::write(fd, data + done, size - done);
    if (put < 0 && errno == EINTR) continue;
    if (put < 0) throw Error(reason());
    done += static_cast<size_t>(put);
  }
}

void TemporaryFile::write(const std::string& bytes) {
  writeAll(fd_, bytes.data(), bytes.size());
}

void TemporaryFile::commit() {
  if (fd_ >= 0) {
    const int fd = releaseFd();
    if (::close(fd) != 0) throw Error(reason());
  }
  if (std::rename(path_.c_str(), target_.c_str()) != 0) throw Error(reason());
  committed_ = true;
}

void removeTemporaryFiles() noexcept {
  for (const bool directories : {false, true})
    for (Slot& slot : g_slots)
      if (slot.state.load() == 2 && slot.directory == directories)
        directories ? ::rmdir(slot.path) : ::unlink(slot.path);
}

void removeTemporaryFilesOnSignals() {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    if (::sigaction(signal, nullptr, &action) != 0 || action.sa_handler == SIG_IGN)
      continue;  // an ignored signal (nohup, a background job) stays ignored
    action = {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace ssao
