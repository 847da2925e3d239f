#pragma once
// Image sequences for `ssao render`: file-name patterns with a frame number in them, frame
// lists, and the frames of one run with every file each of them reads and writes.
#include <optional>
#include <string>
#include <vector>

namespace ssao::cli {

// A path with one frame-number placeholder, as Nuke and oiiotool write them: a run of '#'
// (one digit each: shot.####.exr is frame 7 as shot.0007.exr) or printf's %d / %0Nd.
class FramePattern {
 public:
  // Nothing when `path` has no placeholder; a UsageError naming `option` when it has more
  // than one, or a malformed one ("%5d", "%0d").
  static std::optional<FramePattern> parse(const std::string& path, const std::string& option);
  static bool hasPlaceholder(const std::string& path, const std::string& option);
  std::string path(long frame) const;  // zero-padded to the placeholder's width

 private:
  std::string before_, after_;
  int width_ = 1;
};

// "1001-1100", "1001-1010,1020,1030-1032": frames in the order given, each once. Throws
// UsageError for an empty list, a range that ends before it starts, a repeated frame, a
// negative or non-numeric frame, or more than kMaxFrames frames.
std::vector<long> parseFrameList(const std::string& text);
constexpr long kMaxFrames = 100000;  // over an hour at 24 frames/s

// The frame number of a file of a list of inputs: the last run of digits in its file name
// ("shot.1001.exr" -> 1001). Nothing when the name has no digits.
std::optional<long> frameNumberOf(const std::string& path);

// One frame of a run: what it reads and what it writes (empty: not written).
struct FrameFiles {
  std::optional<long> frame;  // unset for a single input without a number
  std::string input, output, png, report;
};

// What the user named: the positional inputs, -o, --png, --report and --frames.
struct SequenceRequest {
  std::vector<std::string> inputs;
  std::string output, png, report;
  std::string frames;  // empty: not given
};

// The frames of a run. One input without a placeholder and no --frames is the single-frame
// render; a pattern with --frames, or several inputs, is a sequence, whose outputs must then be
// patterns too. Every inconsistency is a UsageError naming the option.
std::vector<FrameFiles> expandFrames(const SequenceRequest& request);

}  // namespace ssao::cli
