#include "options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "config/parse_number.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"

namespace ssao::cli {

namespace {

const std::string kRenderOptions =
    "  -o, --output OUT.exr    the AO image: FLOAT channel Y, 1 open, 0 occluded\n"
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
    "  --depth-encoding linear|zero_to_one|reversed_z   planar view depth (default), or a\n"
    "                          projection's hardware depth with the camera's near and far\n"
    "  --preset NAME           the SSAOSettings instance to start from: default, hq, gtao\n"
    "                          (default: the one of r_ssao_method)\n"
    "  --set NAME=VALUE        an SSAOSettings field or a config variable (repeatable)\n"
    "  --device SUBSTRING      OpenCL device by platform/device name, or 'reference'\n"
    "                          (default: $SSAO_DEVICE, else first GPU, else first CPU)\n"
    "  --sky-depth D           depths >= D are sky (default 1e9)\n"
    "  --seed N                seed of the per-pixel ray rotation (default 0)\n"
    "  --warmup N              run the effect N times before the timed run, so that --report's\n"
    "                          device ms are steady state, not a first launch (default 0)\n"
    "sequences: IN and OUT (and --png, --report) with a frame placeholder, # per digit or\n"
    "%04d (shot.####.exr), or several inputs numbered by the digits in their names; %% is a\n"
    "literal %, and a name with %04d may hold a literal #. One existing IN without --frames:\n"
    "every name is literal.\n"
    "  --frames LIST           the frames of IN's pattern: 1001-1100, or 1001-1010,1020\n"
    "  --keep-going            go on after a frame that fails (default: stop); exit 1 either way\n"
    "  --skip-existing         leave frames whose outputs are all whole files (idempotent farm\n"
    "                          chunks); a missing or broken one is rendered again\n"
    "merging:\n"
    "  --merge                 OUT is a copy of IN, every channel and attribute kept, with the\n"
    "                          AO added as the layer SSAO (ViewLayer.SSAO.Y in a Blender file)\n"
    "  --layer NAME            the AO layer's name (default SSAO); an existing layer is an error\n"
    "  --half                  store the AO as HALF (default FLOAT)\n"
    "  --compression NAME      OUT's compression (default: IN's): " +
    exrCompressionNames() + "\n";

const std::string kSceneOptions =
    "  -o, --output OUT.exr    Z, N.X/N.Y/N.Z, id, terrain.Z, AO.Y (ground truth) and\n"
    "                          AO.stderr; the camera JSON goes to OUT.json beside it\n"
    "                          (not when OUT is a device or a FIFO)\n"
    "  --width W, --height H   image size (default: the scene's; one alone keeps its aspect)\n"
    "  --spp N                 AO rays per pixel (default 256)\n"
    "  --seed S                seed of the AO rays (default 1)\n"
    "  --threads T             worker threads (default: all)\n"
    "  --progress              progress bar on stderr even when it is not a terminal\n";

const std::string kCompareOptions =
    "  --cand-channel NAME     the candidate's AO channel (default Y)\n"
    "  --ref-channel NAME      the reference's AO channel (default AO.Y, else ViewLayer.AO.R)\n"
    "  --depth-channel NAME    depth for the sky and silhouette masks, from the reference,\n"
    "                          else the candidate (default Z, ViewLayer.Depth.Z, depth.Z)\n"
    "  --sky-depth D           depths >= D are sky and not compared (default 1e9)\n"
    "  --diff FILE.exr         candidate - reference per pixel (channel Y, 0 on the sky)\n"
    "  --diff-png FILE.png     the difference in colour: blue too dark, red too open\n"
    "  --json                  the metrics as JSON instead of a table\n";

// OpenEXR's 255 bytes of a channel name, less the ".Y" of the AO channel (a Blender file's view
// layer prefix is checked when the file is read).
constexpr size_t kMaxLayerName = 253;

const std::string kHelpOption = "  -h, --help              this text\n";

}  // namespace

const std::string kRenderUsage =
    "usage: ssao render IN.exr... -o OUT.exr [options]\n" + kRenderOptions + kHelpOption;
const std::string kSceneUsage =
    "usage: ssao scene SCENE.json -o OUT.exr [options]\n" + kSceneOptions + kHelpOption;
const std::string kCompareUsage =
    "usage: ssao compare CAND.exr REF.exr [options]\n"
    "RMSE, MAE, bias, PSNR and SSIM of CAND against REF over the pixels that show geometry,\n"
    "interior and silhouettes apart.\n" +
    kCompareOptions + kHelpOption;
const std::string kDevicesUsage =
    "usage: ssao devices\n"
    "Lists the OpenCL platforms and devices with their capabilities, and the C++ reference\n"
    "(--device reference), which is always there.\n";
const std::string kUsage =
    "usage: ssao render IN.exr... -o OUT.exr [options]\n"
    "       ssao scene SCENE.json -o OUT.exr [options]\n"
    "       ssao compare CAND.exr REF.exr [options]\n"
    "       ssao devices\n"
    "       ssao COMMAND --help\n"
    "render options:\n" +
    kRenderOptions + "scene options:\n" + kSceneOptions + "compare options:\n" + kCompareOptions;

namespace {

bool isBlank(const std::string& text) {
  return text.find_first_not_of(" \t\n\r\f\v") == std::string::npos;
}

}  // namespace

double realOption(const std::string& option, const std::string& text) {
  try {
    return parseReal(text, option);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

template <typename T>
T conventionOption(T (*named)(const std::string&, const std::string&), const std::string& option,
                   const std::string& text) {
  try {
    return named(text, option);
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
  // An empty (or blank) SSAO_DEVICE is as if unset, not a substring every device matches.
  if (const char* d = std::getenv("SSAO_DEVICE"); d && !isBlank(d)) o.device = d;
  std::vector<std::pair<std::string, std::string>> sets;
  std::string merge_option;  // the last of --layer, --half, --compression given

  for (ArgCursor arg(args, {"--set"}); arg.next();) {
    const std::string& a = arg.current();
    if (a == "-h" || a == "--help") {
      o.help = true;
      return o;
    } else if (a == "-o" || a == "--output") {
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
      o.normal_space = conventionOption(normalSpaceNamed, a, arg.value());
    } else if (a == "--depth-encoding") {
      o.depth_encoding = conventionOption(depthEncodingNamed, a, arg.value());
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
      if (isBlank(o.device))
        throw UsageError("--device needs a device name (a substring) or 'reference'");
    } else if (a == "--sky-depth") {
      o.sky_depth = static_cast<float>(realOption(a, arg.value()));
      if (!(o.sky_depth > 0.0f)) throw UsageError("--sky-depth must be > 0");
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned int>(integerOption(a, arg.value(), 0, 0xffffffffL));
    } else if (a == "--warmup") {
      o.warmup = static_cast<int>(integerOption(a, arg.value(), 0, 1000));
    } else if (a == "--frames") {
      o.frames = arg.value();
      if (o.frames.empty()) throw UsageError("--frames needs a frame list, e.g. 1001-1100");
    } else if (a == "--keep-going") {
      o.keep_going = true;
    } else if (a == "--skip-existing") {
      o.skip_existing = true;
    } else if (a == "--merge") {
      o.merge = true;
    } else if (a == "--layer") {
      o.merge_options.layer = arg.value();
      merge_option = a;
      const std::string& l = o.merge_options.layer;
      if (l.empty() || l.front() == '.' || l.back() == '.' || l.find("..") != std::string::npos ||
          std::any_of(l.begin(), l.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
        throw UsageError("--layer needs a name like SSAO or AO.extra (no control characters)");
      if (l.size() > kMaxLayerName)
        throw UsageError("--layer: at most " + std::to_string(kMaxLayerName) +
                         " bytes (OpenEXR's limit on a channel name, with '.Y'), not " +
                         std::to_string(l.size()));
    } else if (a == "--half") {
      o.merge_options.half = true;
      merge_option = a;
    } else if (a == "--compression") {
      o.merge_options.compression = arg.value();
      merge_option = a;
      if (!isExrCompressionName(o.merge_options.compression))
        throw UsageError("--compression must be one of " + exrCompressionNames() + ", not '" +
                         o.merge_options.compression + "'");
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else {
      o.inputs.push_back(a);
    }
  }
  if (o.inputs.empty()) throw UsageError("render needs an input EXR");
  if (o.output.empty()) throw UsageError("render needs -o OUT.exr");
  if (!merge_option.empty() && !o.merge)
    throw UsageError(merge_option + " applies to --merge only");
  o.input = o.inputs.front();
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
