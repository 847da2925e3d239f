#pragma once
// Wall-clock time of the phases of a render, for --report and the sequence summary.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace ssao::cli {

class WallTimes {
 public:
  using Clock = std::chrono::steady_clock;

  // Ends the phase running since the last mark (or construction) and records it as `phase`.
  void mark(const std::string& phase) {
    const Clock::time_point now = Clock::now();
    phases_.emplace_back(phase, std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }
  // Starts the next phase now, not recording the time since the last mark.
  void restart() { last_ = Clock::now(); }
  // Records a phase measured otherwise; the running one goes on.
  void add(const std::string& phase, double ms) { phases_.emplace_back(phase, ms); }
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }
  double total() const {
    double sum = 0.0;
    for (const auto& p : phases_) sum += p.second;
    return sum;
  }

 private:
  Clock::time_point last_ = Clock::now();
  std::vector<std::pair<std::string, double>> phases_;
};

// Milliseconds from this process's start (as the kernel records it, in clock ticks) to now:
// the dynamic loading and static initialisation before main when called first thing there.
// Negative when /proc is not there.
double msSinceProcessStart();

}  // namespace ssao::cli
