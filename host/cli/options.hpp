#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao::cli {

struct RenderOptions {
  // The files of one frame; a sequence's come from expandFrames (frame_sequence.hpp).
  std::string input, output, png, report;
  std::vector<std::string> inputs;  // the positional arguments: files, or one frame pattern
  std::string frames;               // --frames A-B,C (empty: not given)
  bool keep_going = false;          // a sequence goes on after a frame that failed
  bool skip_existing = false;       // a frame whose outputs all exist is not rendered again
  int warmup = 0;                   // effect runs before the timed one (--report's device ms)
  // --merge: a copy of the input with the AO added as a layer, instead of a single channel.
  bool merge = false;
  MergeOptions merge_options;
  ChannelRequest channels;
  std::optional<NormalSpace> normal_space;  // unset: world (Blender's convention)
  DepthEncoding depth_encoding = DepthEncoding::Linear;
  bool ignore_normals = false;
  CameraOptions camera;
  std::string device;  // "" default, "reference" for the C++ path
  float sky_depth;
  unsigned int seed = 0;
  // Resolved from --preset and --set, in that order.
  ConfigVars vars;
  SSAOSettings settings;
  std::string preset;  // the method (ssao/method.hpp) whose instance the settings started from
  bool help = false;   // -h / --help: print kRenderUsage, nothing else parsed
};

// Parses the arguments after "render". Throws UsageError.
RenderOptions parseRenderOptions(const std::vector<std::string>& args);

// Usage texts: each subcommand's (its --help), and kUsage, all of them together.
extern const std::string kRenderUsage, kSceneUsage, kCompareUsage, kDevicesUsage, kUsage;

// Number options, parsed as all user input is (config/parse_number.hpp); errors are usage errors.
double realOption(const std::string& option, const std::string& text);
long integerOption(const std::string& option, const std::string& text, long min, long max);

}  // namespace ssao::cli
