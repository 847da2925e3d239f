#include "options.hpp"

#include <cmath>
#include <cstdlib>

#include "config/parse_number.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"

namespace ssao::cli {

const char* kUsage =
    "usage: ssao render IN.exr -o OUT.exr [options]\n"
    "       ssao scene SCENE.json -o OUT.exr [--width W --height H --spp N]  (--help)\n"
    "       ssao compare CAND.exr REF.exr [--json] [--diff D.exr] [--diff-png D.png]\n"
    "       ssao devices\n"
    "render options:\n"
    "  --png FILE              8-bit grayscale preview of the AO\n"
    "  --report FILE.json      settings, device, per-kernel device ms, total_device_ms\n"
    "  --camera FILE.json      camera (else --fov-x, IN.json / IN.camera.json, EXR Note,\n"
    "                          worldToCamera/worldToNDC attributes)\n"
    "  --fov-x DEG             horizontal field of view for depth-only input\n"
    "  --depth CH              depth channel (default: detected)\n"
    "  --normal PREFIX         normal channels PREFIX.X/Y/Z (default: detected)\n"
    "  --terrain-depth CH      terrain-only depth, for --set r_double_depth_ssao=1\n"
    "  --normal-space world|camera   space of the input normals (default: world)\n"
    "  --no-normals            ignore input normals; reconstruct them from depth\n"
    "  --preset default|hq     the SSAOSettings instance to start from\n"
    "  --set NAME=VALUE        an SSAOSettings field or a config variable (repeatable)\n"
    "  --device SUBSTRING      OpenCL device by platform/device name, or 'reference'\n"
    "                          (default: $SSAO_DEVICE, else first GPU, else first CPU)\n"
    "  --sky-depth D           depths >= D are sky (default 1e9)\n"
    "  --seed N                seed of the per-pixel ray rotation (default 0)\n";

double realOption(const std::string& option, const std::string& text) {
  try {
    return parseReal(text, option);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

long integerOption(const std::string& option, const std::string& text, long min, long max) {
  try {
    return parseInteger(text, option, min, max);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

RenderOptions parseRenderOptions(const std::vector<std::string>& args) {
  RenderOptions o;
  o.sky_depth = kDefaultSkyDepth;
  if (const char* d = std::getenv("SSAO_DEVICE")) o.device = d;
  std::vector<std::pair<std::string, std::string>> sets;

  for (ArgCursor arg(args); arg.next();) {
    const std::string& a = arg.current();
    if (a == "-o" || a == "--output") {
      o.output = arg.value();
    } else if (a == "--png") {
      o.png = arg.value();
    } else if (a == "--report") {
      o.report = arg.value();
    } else if (a == "--camera") {
      o.camera.camera_file = arg.value();
    } else if (a == "--fov-x") {
      const double fov = realOption(a, arg.value());
      if (!(fov > 0.0f && fov < 180.0f)) throw UsageError("--fov-x must be in (0, 180) degrees");
      o.camera.fov_x = static_cast<float>(fov);
    } else if (a == "--depth") {
      o.channels.depth = arg.value();
    } else if (a == "--terrain-depth") {
      o.channels.terrain_depth = arg.value();
    } else if (a == "--normal") {
      o.channels.normal_prefix = arg.value();
    } else if (a == "--normal-space") {
      const std::string& v = arg.value();
      if (v == "world")
        o.normal_space = NormalSpace::World;
      else if (v == "camera")
        o.normal_space = NormalSpace::Camera;
      else
        throw UsageError("--normal-space must be 'world' or 'camera', not '" + v + "'");
    } else if (a == "--no-normals") {
      o.ignore_normals = true;
    } else if (a == "--preset") {
      o.preset = arg.value();
      if (!methodNamed(o.preset))
        throw UsageError("--preset must be one of " + presetNames() + ", not '" + o.preset + "'");
    } else if (a == "--set") {
      const std::string& v = arg.value();
      const size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--set expects NAME=VALUE, got '" + v + "'");
      sets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--device") {
      o.device = arg.value();
    } else if (a == "--sky-depth") {
      o.sky_depth = static_cast<float>(realOption(a, arg.value()));
      if (!(o.sky_depth > 0.0f)) throw UsageError("--sky-depth must be > 0");
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned int>(integerOption(a, arg.value(), 0, 0xffffffffL));
    } else {
      arg.positional(&o.input);
    }
  }
  if (o.input.empty()) throw UsageError("render needs an input EXR");
  if (o.output.empty()) throw UsageError("render needs -o OUT.exr");
  if (o.ignore_normals && !o.channels.normal_prefix.empty())
    throw UsageError("--no-normals and --normal contradict each other");

  try {
    EffectConfig config = configure(o.preset, sets);
    o.settings = config.settings;
    o.vars = config.vars;
    o.preset = config.preset;
  } catch (const Error& e) {
    throw UsageError(std::string("--set: ") + e.what());
  }
  return o;
}

}  // namespace ssao::cli
