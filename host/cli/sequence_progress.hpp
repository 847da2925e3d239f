#pragma once
// What a sequence run says on stderr: on a terminal one bar redrawn in place with frames/s and
// the time left, otherwise one plain line per frame; an error line for each frame that fails;
// a summary at the end.
#include <chrono>
#include <string>

namespace ssao::cli {

struct SequenceTotals {
  int done = 0, failed = 0, skipped = 0;
  int incomplete = 0;      // rendered again: an output was missing or broken (--skip-existing)
  double device_ms = 0.0;  // of the frames done
};

class SequenceProgress {
 public:
  explicit SequenceProgress(int frames);
  void rendered(long frame, const std::string& output, double wall_ms, double device_ms);
  void skipped(long frame, const std::string& output);
  // Before rendering a frame again whose outputs were there but not all whole.
  void incomplete(long frame, const std::string& output);
  void failed(long frame, const std::string& message);
  // The summary line; `stopped` when the run ended at a failure before its last frame.
  void finish(bool stopped);
  const SequenceTotals& totals() const { return totals_; }

 private:
  void line(const std::string& text);  // clears the bar first on a terminal
  void redraw(long frame);
  int frames_;
  bool tty_;
  SequenceTotals totals_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ssao::cli
