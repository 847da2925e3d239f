// The ssao command line: `ssao render` on a G-buffer EXR, `ssao devices`.
// Exit codes: 0 success, 1 an error in the input or while rendering, 2 a usage error.
// Every error is one line on stderr; no output file is left behind on failure.
#include <unistd.h>

#include <CL/opencl.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "options.hpp"
#include "report.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/png_io.hpp"

namespace ssao::cli {
namespace {

namespace fs = std::filesystem;

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

void checkOutputs(const RenderOptions& o) {
  const std::vector<const std::string*> outputs = {&o.output, &o.png, &o.report};
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i]->empty()) continue;
    if (samePath(*outputs[i], o.input))
      throw Error("refusing to write over the input '" + o.input + "'");
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j]->empty() && samePath(*outputs[i], *outputs[j]))
        throw Error("two outputs name the same file '" + *outputs[i] + "'");
  }
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw Error("cannot write '" + path + "'");
}

// All outputs of a render are first written beside their targets under temporary names, and
// renamed into place only once every one of them was written: a failure leaves neither a
// partial set of outputs nor a damaged earlier one.
class StagedOutputs {
 public:
  std::string stage(const std::string& target) {
    targets_.push_back(target);
    staged_.push_back(target + ".partial-" + std::to_string(::getpid()));
    return staged_.back();
  }
  void commit() {
    for (size_t i = 0; i < staged_.size(); ++i)
      if (std::rename(staged_[i].c_str(), targets_[i].c_str()) != 0)
        throw Error("cannot move the output into place at '" + targets_[i] + "'");
    staged_.clear();
  }
  ~StagedOutputs() {
    for (const std::string& path : staged_) std::remove(path.c_str());
  }

 private:
  std::vector<std::string> targets_, staged_;
};

int render(const std::vector<std::string>& args) {
  const RenderOptions o = parseRenderOptions(args);
  checkOutputs(o);
  ChannelRequest channels = o.channels;
  const GBuffer g = readGBuffer(o.input, channels);
  const ResolvedCamera camera = resolveCamera(o.camera, o.input, g);

  FrameInput frame;
  frame.width = g.width;
  frame.height = g.height;
  frame.depth = g.depth.data();
  frame.camera = camera.camera;
  frame.sky_depth = o.sky_depth;
  frame.seed = o.seed;
  frame.normal_space = o.normal_space.value_or(NormalSpace::World);
  const bool use_normals = !o.ignore_normals && !g.normals.empty();
  if (use_normals) {
    if (frame.normal_space == NormalSpace::World && !camera.has_rotation)
      throw Error("world-space normals need the camera rotation, which " + camera.source +
                  " does not give: pass --camera FILE.json, --normal-space camera or --no-normals");
    frame.normals = g.normals.data();
  }

  std::unique_ptr<Device> device;
  std::unique_ptr<SSAOEffect> effect;
  if (o.device == "reference") {
    effect = makeReferenceEffect(g.width, g.height);
  } else {
    device = std::make_unique<Device>(o.device);
    effect = makeOpenCLEffect(*device, g.width, g.height);
  }
  effect->RenderSSAOEffect(frame, o.settings, o.vars);
  effect->BlurSSAO(o.settings);
  const std::vector<float> ao = effect->ao();
  for (float v : ao)
    if (!(v >= 0.0f && v <= 1.0f)) throw Error("internal error: AO outside [0, 1]");

  StagedOutputs outputs;
  writeSingleChannelExr(outputs.stage(o.output), g.width, g.height, ao, "Y");
  if (!o.png.empty()) writeGrayPng(outputs.stage(o.png), g.width, g.height, ao);
  if (!o.report.empty()) {
    const RenderRecord record{
        o, g, camera, use_normals, effect->deviceName(), device != nullptr, effect->timings()};
    writeText(outputs.stage(o.report), reportJson(record));
  }
  outputs.commit();
  return 0;
}

int devices() {
  for (const DeviceInfo& d : listDevices()) {
    std::cout << d.platform << " / " << d.name << "\n"
              << "  type " << d.type << ", " << d.version << ", driver " << d.driver_version << ", "
              << d.c_version << "\n"
              << "  compute units " << d.compute_units << ", max work-group "
              << d.max_work_group_size << ", global memory " << (d.global_mem_bytes >> 20)
              << " MiB, max buffer " << (d.max_alloc_bytes >> 20) << " MiB, images "
              << (d.image_support ? "yes" : "no") << "\n";
  }
  std::cout << "reference (scalar C++, always available: --device reference)\n";
  return 0;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace
}  // namespace ssao::cli

int main(int argc, char** argv) {
  using namespace ssao::cli;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "render") return render(rest);
    if (args[0] == "devices") return devices();
    throw UsageError("unknown command '" + args[0] + "' (try --help)");
  } catch (const UsageError& e) {
    std::cerr << "ssao: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const cl::Error& e) {
    std::cerr << "ssao: OpenCL error in " << e.what() << " (" << e.err() << ")\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ssao: " << oneLine(e.what()) << "\n";
    return 1;
  }
}
