// `ssao render IN.exr -o OUT.exr ...`: a G-buffer EXR in, an AO EXR (+ PNG, + report) out.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options.hpp"
#include "output_files.hpp"
#include "report.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/png_io.hpp"

namespace ssao::cli {
namespace {

// Every file the run reads is an input, never an output: the EXR and the camera file.
void checkOutputs(const RenderOptions& o) {
  const std::string camera_file = cameraFileFor(o.camera, o.input);
  const std::vector<const std::string*> outputs = {&o.output, &o.png, &o.report};
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i]->empty()) continue;
    checkDestination(*outputs[i]);
    if (samePath(*outputs[i], o.input))
      throw Error("refusing to write over the input '" + o.input + "'");
    if (!camera_file.empty() && samePath(*outputs[i], camera_file))
      throw Error("refusing to write over the camera file '" + camera_file + "'");
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j]->empty() && samePath(*outputs[i], *outputs[j]) &&
          !isDeviceOrFifo(*outputs[i]))
        throw Error("two outputs name the same file '" + *outputs[i] + "'");
  }
}

}  // namespace

int renderCommand(const Args& args) {
  const RenderOptions o = parseRenderOptions(args);
  if (o.help) {
    std::cout << kRenderUsage;
    return 0;
  }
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
  if (!g.terrain_depth.empty()) frame.terrain_depth = g.terrain_depth.data();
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
        o, g, camera, use_normals, effect->deviceName(), effect->deviceTiming(), effect->timings()};
    writeText(outputs.stage(o.report), reportJson(record));
  }
  outputs.commit();
  return 0;
}

}  // namespace ssao::cli
