#include "frame_renderer.hpp"

#include "output_files.hpp"
#include "report.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/frame_io.hpp"
#include "ssao/png_io.hpp"

namespace ssao::cli {
namespace {

// Every file the frame reads is an input, never an output: the EXR and the camera file.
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

double deviceMilliseconds(const std::vector<KernelTiming>& timings) {
  double sum = 0.0;
  for (const KernelTiming& t : timings) sum += t.device_ms;
  return sum;
}

}  // namespace

FrameRenderer::FrameRenderer(const RenderOptions& options) {
  if (options.device != "reference") device_ = std::make_unique<Device>(options.device);
}

SSAOEffect& FrameRenderer::effectFor(int width, int height) {
  if (!effect_ || effect_->width() != width || effect_->height() != height) {
    effect_.reset();
    effect_ =
        device_ ? makeOpenCLEffect(*device_, width, height) : makeReferenceEffect(width, height);
  }
  return *effect_;
}

LoadedFrame FrameRenderer::load(const RenderOptions& o, WallTimes wall) {
  checkOutputs(o);
  // A merge fails on a layer collision before any work.
  if (o.merge) mergedAoChannel(o.input, o.merge_options);
  LoadedFrame loaded{o, readFrame(o.input, o.channels), {}, false, {}};
  wall.mark("exr_read");
  loaded.camera = resolveCamera(o.camera, o.input, loaded.gbuffer);
  loaded.use_normals = !o.ignore_normals && !loaded.gbuffer.normals.empty();
  if (loaded.use_normals && o.normal_space.value_or(NormalSpace::World) == NormalSpace::World &&
      !loaded.camera.has_rotation)
    throw Error("world-space normals need the camera rotation, which " + loaded.camera.source +
                " does not give: pass --camera FILE.json, --normal-space camera or --no-normals");
  wall.mark("camera");
  loaded.wall = wall;
  return loaded;
}

RenderedFrame FrameRenderer::compute(LoadedFrame loaded) {
  RenderedFrame rendered;
  rendered.loaded = std::move(loaded);
  const RenderOptions& o = rendered.loaded.options;
  const GBuffer& g = rendered.loaded.gbuffer;
  WallTimes& wall = rendered.loaded.wall;
  wall.restart();  // a frame loaded ahead waited for the one before

  FrameOptions frame_options;
  frame_options.normal_space = o.normal_space.value_or(NormalSpace::World);
  frame_options.depth_encoding = o.depth_encoding;
  frame_options.sky_depth = o.sky_depth;
  frame_options.seed = o.seed;
  frame_options.normals = rendered.loaded.use_normals;
  const FrameInput frame = g.view(rendered.loaded.camera.camera, frame_options);

  SSAOEffect& effect = effectFor(g.width, g.height);
  wall.mark("effect_setup");  // the program cache (or compilation) and the buffers
  const int warmups = runs_ == 0 ? o.warmup : 0;
  for (int i = 0; i < warmups; ++i) {
    effect.RenderSSAOEffect(frame, o.settings, o.vars);
    effect.BlurSSAO(o.settings);
    effect.ao();
  }
  if (warmups > 0) wall.mark("warmup");
  rendered.runs_before = runs_ + warmups;
  runs_ = rendered.runs_before + 1;
  effect.RenderSSAOEffect(frame, o.settings, o.vars);
  effect.BlurSSAO(o.settings);
  rendered.ao = effect.ao();
  rendered.timings = effect.timings();
  rendered.device_name = effect.deviceName();
  rendered.device_timing = effect.deviceTiming();
  wall.mark("effect");  // upload, kernels, download
  for (float v : rendered.ao)
    if (!(v >= 0.0f && v <= 1.0f)) throw Error("internal error: AO outside [0, 1]");
  return rendered;
}

FrameResult FrameRenderer::write(RenderedFrame& r) {
  const RenderOptions& o = r.loaded.options;
  const GBuffer& g = r.loaded.gbuffer;
  WallTimes& wall = r.loaded.wall;
  StagedOutputs outputs;
  outputs.write(o.output, [&](const std::string& path) {
    if (o.merge)
      writeMergedExr(o.input, path, r.ao, o.merge_options);
    else
      writeSingleChannelExr(path, g.width, g.height, r.ao, "Y");
  });
  if (!o.png.empty())
    outputs.write(o.png,
                  [&](const std::string& path) { writeGrayPng(path, g.width, g.height, r.ao); });
  wall.mark("exr_write");
  if (!o.report.empty()) {
    const RenderRecord record{o,
                              g,
                              r.loaded.camera,
                              r.loaded.use_normals,
                              r.device_name,
                              r.device_timing,
                              r.timings,
                              r.runs_before,
                              wall.phases()};
    outputs.write(o.report, [&](const std::string& path) { writeText(path, reportJson(record)); });
  }
  outputs.commit();
  wall.mark("commit");
  return {deviceMilliseconds(r.timings), wall};
}

}  // namespace ssao::cli
