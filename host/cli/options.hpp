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
  std::string input, output, png, report;
  ChannelRequest channels;
  std::optional<NormalSpace> normal_space;  // unset: world (Blender's convention)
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
