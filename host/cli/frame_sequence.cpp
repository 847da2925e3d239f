#include "frame_sequence.hpp"

#include <cctype>
#include <filesystem>
#include <set>

#include "commands.hpp"
#include "options.hpp"

namespace ssao::cli {

namespace {

// Where a placeholder starts and how long it is, or npos.
struct Placeholder {
  size_t at = std::string::npos, length = 0;
  int width = 1;
};

// The %d or %0Nd at `at` (which holds '%'), or length 0 when it is none.
Placeholder printfAt(const std::string& path, size_t at, const std::string& option) {
  size_t end = at + 1;
  while (end < path.size() && std::isdigit(static_cast<unsigned char>(path[end]))) ++end;
  if (end >= path.size() || path[end] != 'd') return {};
  const std::string digits = path.substr(at + 1, end - at - 1);
  Placeholder p{at, end + 1 - at, 1};
  if (!digits.empty()) {
    if (digits[0] != '0' || digits.size() < 2 || digits.size() > 3)
      throw UsageError(option + ": '" + path.substr(at, p.length) + "' in '" + path +
                       "' is not a frame placeholder (use %d or %0Nd)");
    p.width = std::stoi(digits.substr(1));
    if (p.width < 1 || p.width > 18)
      throw UsageError(option + ": padding of '" + path.substr(at, p.length) + "' in '" + path +
                       "' must be 1 to 18 digits");
  }
  return p;
}

// The printf placeholders of `path` ("%%" is a literal '%'); when it has none, its runs of '#'.
// So a name with %04d may hold a literal '#'.
std::vector<Placeholder> placeholders(const std::string& path, const std::string& option) {
  std::vector<Placeholder> found;
  for (size_t i = 0; i < path.size();) {
    if (path.compare(i, 2, "%%") == 0) {
      i += 2;
    } else if (path[i] == '%') {
      const Placeholder p = printfAt(path, i, option);
      if (p.length) found.push_back(p);
      i += p.length ? p.length : 1;
    } else {
      ++i;
    }
  }
  if (!found.empty()) return found;
  for (size_t i = 0; i < path.size();) {
    if (path[i] == '#') {
      size_t end = i;
      while (end < path.size() && path[end] == '#') ++end;
      if (end - i > 18) throw UsageError(option + ": more than 18 '#' in '" + path + "'");
      found.push_back({i, end - i, static_cast<int>(end - i)});
      i = end;
    } else {
      ++i;
    }
  }
  return found;
}

// A pattern's literal text: "%%" stands for '%'.
std::string literal(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
  }
  return out;
}

// True when `path` would read as a pattern (a malformed placeholder counts).
bool looksLikePattern(const std::string& path) {
  try {
    return FramePattern::hasPlaceholder(path, "input");
  } catch (const UsageError&) {
    return true;
  }
}

bool isFile(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::is_regular_file(path, ignored);
}

long frameNumber(const std::string& text, const std::string& whole) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--frames: '" + text + "' in '" + whole +
                     "' is not a frame number (0 to 999999999)");
  return std::stol(text);
}

bool isSequenceOutput(const std::string& path) {
  return !path.empty() && FramePattern::hasPlaceholder(path, "-o");
}

// The --png or --report pattern of a sequence: required to be one when given.
std::optional<FramePattern> sequenceOutput(const std::string& path, const std::string& option) {
  if (path.empty()) return std::nullopt;
  auto pattern = FramePattern::parse(path, option);
  if (!pattern)
    throw UsageError(option + " '" + path +
                     "' has no frame placeholder: every frame of a sequence writes its own "
                     "(use # or %04d)");
  return pattern;
}

}  // namespace

bool FramePattern::hasPlaceholder(const std::string& path, const std::string& option) {
  return !placeholders(path, option).empty();
}

std::optional<FramePattern> FramePattern::parse(const std::string& path,
                                                const std::string& option) {
  const std::vector<Placeholder> found = placeholders(path, option);
  if (found.empty()) return std::nullopt;
  if (found.size() > 1)
    throw UsageError(option + ": '" + path + "' has " + std::to_string(found.size()) +
                     " frame placeholders; one is allowed");
  FramePattern p;
  p.before_ = literal(path.substr(0, found[0].at));
  p.after_ = literal(path.substr(found[0].at + found[0].length));
  p.width_ = found[0].width;
  return p;
}

std::string FramePattern::path(long frame) const {
  std::string digits = std::to_string(frame);
  if (digits.size() < static_cast<size_t>(width_))
    digits.insert(0, static_cast<size_t>(width_) - digits.size(), '0');
  return before_ + digits + after_;
}

std::vector<long> parseFrameList(const std::string& text) {
  std::vector<long> frames;
  std::set<long> seen;
  size_t start = 0;
  do {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const size_t dash = item.find('-', 1);
    const long first = frameNumber(dash == std::string::npos ? item : item.substr(0, dash), text);
    const long last = dash == std::string::npos ? first : frameNumber(item.substr(dash + 1), text);
    if (last < first) throw UsageError("--frames: range '" + item + "' ends before it starts");
    if (last - first + 1 + static_cast<long>(frames.size()) > kMaxFrames)
      throw UsageError("--frames: more than " + std::to_string(kMaxFrames) + " frames in '" + text +
                       "'");
    for (long f = first; f <= last; ++f) {
      if (!seen.insert(f).second)
        throw UsageError("--frames: frame " + std::to_string(f) + " is listed twice in '" + text +
                         "'");
      frames.push_back(f);
    }
    start = comma + 1;
  } while (start <= text.size());
  return frames;
}

std::optional<long> frameNumberOf(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const size_t last = name.find_last_of("0123456789");
  if (last == std::string::npos) return std::nullopt;
  size_t first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(name[first - 1]))) --first;
  const std::string digits = name.substr(first, last + 1 - first);
  if (digits.size() > 9) return std::nullopt;
  return std::stol(digits);
}

std::vector<FrameFiles> expandFrames(const SequenceRequest& r) {
  if (r.inputs.empty()) throw UsageError("render needs an input EXR");
  const bool frames_given = !r.frames.empty();
  // One existing file and no --frames: every name is literal ('take#2.exr', '100%.exr'), but
  // for a shell glob that matched one numbered file of a sequence with -o a pattern.
  const bool one_file = !frames_given && r.inputs.size() == 1 && isFile(r.inputs[0]);
  if (one_file &&
      (looksLikePattern(r.inputs[0]) || !looksLikePattern(r.output) || !frameNumberOf(r.inputs[0])))
    return {{std::nullopt, r.inputs[0], r.output, r.png, r.report}};
  const auto input_pattern = FramePattern::parse(r.inputs[0], "input");
  for (size_t i = 1; i < r.inputs.size(); ++i)
    if (FramePattern::hasPlaceholder(r.inputs[i], "input") || input_pattern)
      throw UsageError("a frame pattern ('" + (input_pattern ? r.inputs[0] : r.inputs[i]) +
                       "') is one input: give the frames with --frames, not a list of inputs");

  if (!frames_given && !input_pattern && !isSequenceOutput(r.output)) {
    if (r.inputs.size() > 1)
      throw UsageError("-o '" + r.output + "' has no frame placeholder, but there are " +
                       std::to_string(r.inputs.size()) + " inputs (use # or %04d in -o)");
    return {{std::nullopt, r.inputs[0], r.output, r.png, r.report}};
  }

  if (frames_given && !input_pattern)
    throw UsageError(
        "--frames needs a frame pattern as the input (shot.####.exr or "
        "shot.%04d.exr), got '" +
        r.inputs[0] + "'");
  const auto output = FramePattern::parse(r.output, "-o");
  if (!output)
    throw UsageError("-o '" + r.output +
                     "' has no frame placeholder: every frame of a sequence writes its own "
                     "(use # or %04d)");
  const auto png = sequenceOutput(r.png, "--png");
  const auto report = sequenceOutput(r.report, "--report");
  const auto files = [&](long frame, const std::string& input) {
    return FrameFiles{frame, input, output->path(frame), png ? png->path(frame) : "",
                      report ? report->path(frame) : ""};
  };

  std::vector<FrameFiles> out;
  if (frames_given || input_pattern) {
    if (!frames_given)
      throw UsageError("the input '" + r.inputs[0] +
                       "' is a frame pattern: give its frames with --frames A-B");
    for (long frame : parseFrameList(r.frames))
      out.push_back(files(frame, input_pattern->path(frame)));
    return out;
  }
  // A list of inputs (a shell glob): each is numbered by the digits in its name.
  std::set<long> seen;
  for (const std::string& input : r.inputs) {
    const auto frame = frameNumberOf(input);
    if (!frame)
      throw UsageError("input '" + input +
                       "' has no frame number in its name, which -o's pattern needs");
    if (!seen.insert(*frame).second)
      throw UsageError("two inputs have frame number " + std::to_string(*frame) + " ('" + input +
                       "' is the second)");
    out.push_back(files(*frame, input));
  }
  return out;
}

}  // namespace ssao::cli
