// Error against ground truth, per scene and per mode: every data/scenes/*.json ray traced by the
// scene renderer, and the Blender/Cycles fixtures in data/blender. Neutral settings with
// Radius = the scene's AO distance; no blur, or one pass (--blur), or each mode's preset blur
// (--preset-blur: its instance's BlurPassCount and BlurTapCount). Markdown tables on stdout.
//
//   ssao_accuracy DATA_DIR [--width 640 --height 360 --spp 256] [--blur | --preset-blur]
//                 [--scenes SUBSTRING] [--device SUBSTRING]
//
// --scenes: only the scenes (and fixtures) whose name contains SUBSTRING.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "ssao/camera.hpp"
#include "ssao/compare.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/exr_io.hpp"

namespace {

struct Mode {
  const char* name;
  ssao::ConfigVars vars;
  bool needs_terrain;
};

std::vector<Mode> modes() {
  std::vector<Mode> m;
  ssao::ConfigVars v;
  for (const ssao::Method& method : ssao::methods()) {
    v.r_ssao_method = method.id;
    m.push_back({method.spec_name, v, false});
  }
  v = {};
  v.r_half_scale_ssao = 1;
  m.push_back({"Half", v, false});
  v = {};
  v.r_optimized_ssao = 1;
  m.push_back({"Optimized", v, false});
  v = {};
  v.r_double_depth_ssao = 1;
  m.push_back({"DoubleDepth", v, true});
  return m;
}

std::string fmt(const std::optional<double>& v) {
  char text[32];
  std::snprintf(text, sizeof text, v ? "%.4f" : "n/a", v ? *v : 0.0);
  return text;
}

struct Frame {
  std::string name;
  ssao::GBuffer g;
  std::vector<float> truth;
  ssao::Camera camera;
  float radius;
};

enum class Blur { kNone, kOnePass, kPreset };

void report(ssao::Device& device, const Frame& f, Blur blur) {
  const ssao::GBuffer& g = f.g;
  const std::vector<float> open(g.depth.size(), 1.0f);
  const auto base = ssao::compareAO(g.width, g.height, open, f.truth, g.depth).interior;
  std::cout << "| " << f.name << " | no AO | " << fmt(base.rmse) << " | " << fmt(base.mae_open)
            << " | " << fmt(base.mae_occluded) << " |\n";
  auto effect = ssao::makeOpenCLEffect(device, g.width, g.height);
  for (const Mode& m : modes()) {
    if (m.needs_terrain && g.terrain_depth.empty()) continue;
    const ssao::SSAOSettings& instance = ssao::settingsFor(m.vars);
    ssao::SSAOSettings s = ssao::neutralSSAOSettings(f.radius, instance);
    if (blur == Blur::kOnePass) s.BlurPassCount = 1;
    if (blur == Blur::kPreset) s = ssao::withBlurOf(s, instance);
    ssao::FrameOptions options;
    options.terrain = m.needs_terrain;
    effect->RenderSSAOEffect(g.view(f.camera, options), s, m.vars);
    effect->BlurSSAO(s);
    const auto c = ssao::compareAO(g.width, g.height, effect->ao(), f.truth, g.depth).interior;
    std::cout << "| " << f.name << " | " << m.name << " | " << fmt(c.rmse) << " | "
              << fmt(c.mae_open) << " | " << fmt(c.mae_occluded) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: ssao_accuracy DATA_DIR [--width W --height H --spp N] [--blur | "
                 "--preset-blur] [--scenes SUBSTRING] [--device SUBSTRING]\n";
    return 2;
  }
  const std::filesystem::path data = argv[1];
  int width = 640, height = 360, spp = 256;
  Blur blur = Blur::kNone;
  std::string device_selector, only;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--width")
      width = std::atoi(next().c_str());
    else if (a == "--height")
      height = std::atoi(next().c_str());
    else if (a == "--spp")
      spp = std::atoi(next().c_str());
    else if (a == "--blur")
      blur = Blur::kOnePass;
    else if (a == "--preset-blur")
      blur = Blur::kPreset;
    else if (a == "--scenes")
      only = next();
    else if (a == "--device")
      device_selector = next();
    else {
      std::cerr << "ssao_accuracy: unknown option " << a << "\n";
      return 2;
    }
  }
  try {
    ssao::Device device(device_selector);
    std::cout << "| scene | mode | RMSE | MAE_open | MAE_occluded |\n|---|---|---|---|---|\n";
    std::vector<std::filesystem::path> scenes;
    for (const auto& e : std::filesystem::directory_iterator(data / "scenes"))
      if (e.path().extension() == ".json" &&
          e.path().stem().string().find(only) != std::string::npos)
        scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
    for (const auto& path : scenes) {
      ssao::SceneRenderOptions options;
      options.width = width;
      options.height = height;
      options.spp = spp;
      const ssao::SceneRender r = ssao::renderScene(ssao::loadScene(path.string()), options);
      report(device, {path.stem().string(), ssao::sceneGBuffer(r), r.ao, r.camera, r.ao_distance},
             blur);
    }
    for (const char* name : {"sphere_on_floor", "crease_box", "pillars_wall"}) {
      if (std::string(name).find(only) == std::string::npos) continue;
      const std::string base = (data / "blender" / name).string();
      std::ifstream json_file(base + ".json");
      std::stringstream text;
      text << json_file.rdbuf();
      const auto truth = ssao::readExrChannels(base + ".exr", {"ViewLayer.AO.R"});
      report(device,
             {std::string("blender/") + name, ssao::readGBuffer(base + ".exr", {}), truth.values[0],
              ssao::cameraFromJson(text.str()),
              nlohmann::json::parse(text.str()).at("ao_distance").get<float>()},
             blur);
    }
  } catch (const std::exception& e) {
    std::cerr << "ssao_accuracy: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
