#pragma once
// A progress bar on stderr: redrawn in place on a terminal, one plain line per step otherwise.
#include <string>

namespace ssao::bench {

class Progress {
 public:
  explicit Progress(int total);
  void step(const std::string& what);  // starts the next step
  void finish();

 private:
  int total_, done_ = 0;
  bool tty_;
};

}  // namespace ssao::bench
