#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace ssao::bench {

Progress::Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::step(const std::string& what) {
  ++done_;
  if (!tty_) {
    std::fprintf(stderr, "[%d/%d] %s\n", done_, total_, what.c_str());
    return;
  }
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * (done_ - 1) / total_ : 0;
  std::fprintf(stderr, "\r\033[K[%s%s] %d/%d %s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done_, total_, what.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_)
    std::fprintf(stderr, "\r\033[K[%s] %d/%d done\n", std::string(30, '#').c_str(), total_, total_);
}

}  // namespace ssao::bench
