#include <cmath>

#include "ssao/error.hpp"
#include "suite.hpp"

namespace ssao::stability {

Scene loadSuiteScene(const std::string& name) {
  return loadScene(std::string(SSAO_DATA_DIR) + "/scenes/" + name + ".json");
}

Frame renderFrame(const Scene& scene, int width, int height, int spp) {
  SceneRenderOptions options;
  options.width = width;
  options.height = height;
  options.spp = spp;
  Frame f;
  f.render = renderScene(scene, options);
  f.gbuffer = sceneGBuffer(f.render);
  // Kept in `gbuffer`, or not used: the temporal cases keep 128 frames.
  f.render.nx = f.render.ny = f.render.nz = f.render.ao_stderr = {};
  return f;
}

const Frame& sceneFrame(Context& context, const std::string& name, int width, int height, int spp) {
  const std::string key =
      name + "@" + std::to_string(width) + "x" + std::to_string(height) + "/" + std::to_string(spp);
  return context.frame(key, [&] { return renderFrame(loadSuiteScene(name), width, height, spp); });
}

Context::Context(const std::string& device_selector) : device_(device_selector) {}

const Frame& Context::frame(const std::string& key, const std::function<Frame()>& make) {
  auto it = frames_.find(key);
  if (it == frames_.end()) it = frames_.emplace(key, make()).first;
  return it->second;
}

std::vector<float> Context::run(const Frame& frame, const Mode& mode, const RunOptions& options) {
  auto& effect = effects_[{frame.render.width, frame.render.height, options.reference}];
  if (!effect)
    effect = options.reference ? makeReferenceEffect(frame.render.width, frame.render.height)
                               : makeOpenCLEffect(device_, frame.render.width, frame.render.height);
  SSAOSettings settings = modeSettings(mode, frame.render.ao_distance);
  if (options.settings) options.settings(settings);
  ConfigVars vars = mode.vars;
  if (options.vars) options.vars(vars);
  for (const auto& [name, value] : overrides_)
    if (!setConfigVar(vars, name, value)) setSettingsField(settings, name, value);
  FrameOptions frame_options;
  frame_options.seed = options.seed;
  frame_options.normals = !options.reconstruct_normals;
  frame_options.terrain = mode.terrain;
  effect->RenderSSAOEffect(frame.gbuffer.view(frame.render.camera, frame_options), settings, vars);
  effect->BlurSSAO(settings);
  std::vector<float> ao = effect->ao();
  size_t invalid = 0;
  for (size_t i = 0; i < ao.size(); ++i) {
    const bool in_range = ao[i] >= 0.0f && ao[i] <= 1.0f;  // false for NaN
    if (!in_range || (isSky(frame.render.depth[i]) && ao[i] != 1.0f)) ++invalid;
  }
  invalid_[mode.name] += invalid;
  ++runs_[mode.name];
  return ao;
}

void Context::setOverrides(const std::vector<std::pair<std::string, std::string>>& sets) {
  SSAOSettings settings = kDefaultSSAOSettings;
  ConfigVars vars;
  for (const auto& [name, value] : sets)
    if (!setConfigVar(vars, name, value) && !setSettingsField(settings, name, value))
      throw Error("--set: unknown name '" + name + "'");
  overrides_ = sets;
}

size_t Context::invalidPixels(const std::string& mode) const {
  auto it = invalid_.find(mode);
  return it == invalid_.end() ? 0 : it->second;
}

size_t Context::runs(const std::string& mode) const {
  auto it = runs_.find(mode);
  return it == runs_.end() ? 0 : it->second;
}

}  // namespace ssao::stability
