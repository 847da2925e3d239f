#include "sequence_progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace ssao::cli {
namespace {

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Device milliseconds, or what stands for a device that measured nothing (NaN timings).
std::string deviceMs(double ms) {
  return std::isnan(ms) ? "not measured" : fixed(ms, 1) + " ms";
}

std::string minutesSeconds(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

SequenceProgress::SequenceProgress(int frames)
    : frames_(frames), tty_(::isatty(STDERR_FILENO) != 0) {}

void SequenceProgress::line(const std::string& text) {
  std::fprintf(stderr, "%s%s\n", tty_ ? "\r\033[K" : "", text.c_str());
}

void SequenceProgress::redraw(long frame) {
  const int handled = totals_.done + totals_.failed + totals_.skipped;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0.0 ? handled / seconds : 0.0;
  constexpr int kWidth = 30;
  const int filled = frames_ > 0 ? kWidth * handled / frames_ : kWidth;
  std::string bar = "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] " +
                    std::to_string(handled) + "/" + std::to_string(frames_) + " frame " +
                    std::to_string(frame) + "  " + fixed(rate, 1) + " frames/s";
  if (rate > 0.0) bar += "  ETA " + minutesSeconds((frames_ - handled) / rate);
  std::fprintf(stderr, "\r\033[K%s", bar.c_str());
  std::fflush(stderr);
}

void SequenceProgress::rendered(long frame, const std::string& output, double wall_ms,
                                double device_ms) {
  ++totals_.done;
  totals_.device_ms += device_ms;
  if (tty_) return redraw(frame);
  const int handled = totals_.done + totals_.failed + totals_.skipped;
  line("ssao: frame " + std::to_string(frame) + " -> '" + output + "' (" + std::to_string(handled) +
       "/" + std::to_string(frames_) + ", " + fixed(wall_ms, 1) + " ms, device " +
       deviceMs(device_ms) + ")");
}

void SequenceProgress::skipped(long frame, const std::string& output) {
  ++totals_.skipped;
  if (tty_) return redraw(frame);
  line("ssao: frame " + std::to_string(frame) + " skipped: '" + output + "' exists");
}

void SequenceProgress::incomplete(long frame, const std::string& output) {
  ++totals_.incomplete;
  line("ssao: frame " + std::to_string(frame) + ": '" + output +
       "' (or another of its outputs) is missing or incomplete: rendering it again");
}

void SequenceProgress::failed(long frame, const std::string& message) {
  ++totals_.failed;
  line("ssao: frame " + std::to_string(frame) + ": " + message);
  if (tty_) redraw(frame);
}

void SequenceProgress::finish(bool stopped) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const SequenceTotals& t = totals_;
  std::string summary = "ssao: " + std::to_string(t.done) + " done, " + std::to_string(t.failed) +
                        " failed, " + std::to_string(t.skipped) + " skipped of " +
                        std::to_string(frames_) + " frames in " + fixed(seconds, 2) + " s";
  if (t.done > 0)
    summary += " (" + fixed(seconds * 1e3 / t.done, 1) + " ms wall, " +
               deviceMs(t.device_ms / t.done) + " device per frame done)";
  if (t.incomplete > 0)
    summary += "; " + std::to_string(t.incomplete) + " rendered again (incomplete outputs)";
  if (stopped) summary += "; stopped at the first failure (--keep-going goes on)";
  line(summary);
}

}  // namespace ssao::cli
