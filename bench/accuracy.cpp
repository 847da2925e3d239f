// Error against ground truth, per scene and per mode: every data/scenes/*.json ray traced by the
// scene renderer, and the Blender/Cycles fixtures in data/blender. Neutral settings with
// Radius = the scene's AO distance (BlurPassCount 0) unless --blur; Markdown tables on stdout.
//
//   ssao_accuracy DATA_DIR [--width 640 --height 360 --spp 256] [--blur] [--device SUBSTRING]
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
  int width, height;
  std::vector<float> depth, terrain, truth;
  std::vector<glm::vec3> normals;
  ssao::Camera camera;
  float radius;
};

ssao::FrameInput input(const Frame& f, bool terrain) {
  ssao::FrameInput in;
  in.width = f.width;
  in.height = f.height;
  in.depth = f.depth.data();
  in.normals = f.normals.data();
  in.camera = f.camera;
  if (terrain && !f.terrain.empty()) in.terrain_depth = f.terrain.data();
  return in;
}

void report(ssao::Device& device, const Frame& f, bool blur) {
  ssao::SSAOSettings settings = ssao::neutralSSAOSettings(f.radius);
  if (blur) settings.BlurPassCount = 1;
  const std::vector<float> open(f.depth.size(), 1.0f);
  const auto base = ssao::compareAO(f.width, f.height, open, f.truth, f.depth).interior;
  std::cout << "| " << f.name << " | no AO | " << fmt(base.rmse) << " | " << fmt(base.mae_open)
            << " | " << fmt(base.mae_occluded) << " |\n";
  auto effect = ssao::makeOpenCLEffect(device, f.width, f.height);
  for (const Mode& m : modes()) {
    if (m.needs_terrain && f.terrain.empty()) continue;
    ssao::SSAOSettings s = ssao::neutralSSAOSettings(f.radius, ssao::settingsFor(m.vars));
    s.BlurPassCount = settings.BlurPassCount;
    effect->RenderSSAOEffect(input(f, m.needs_terrain), s, m.vars);
    effect->BlurSSAO(s);
    const auto c = ssao::compareAO(f.width, f.height, effect->ao(), f.truth, f.depth).interior;
    std::cout << "| " << f.name << " | " << m.name << " | " << fmt(c.rmse) << " | "
              << fmt(c.mae_open) << " | " << fmt(c.mae_occluded) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: ssao_accuracy DATA_DIR [--width W --height H --spp N] [--blur]\n";
    return 2;
  }
  const std::filesystem::path data = argv[1];
  int width = 640, height = 360, spp = 256;
  bool blur = false;
  std::string device_selector;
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
      blur = true;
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
      if (e.path().extension() == ".json") scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
    for (const auto& path : scenes) {
      ssao::SceneRenderOptions options;
      options.width = width;
      options.height = height;
      options.spp = spp;
      const ssao::SceneRender r = ssao::renderScene(ssao::loadScene(path.string()), options);
      Frame f{path.stem().string(), r.width, r.height, r.depth, r.terrain_depth, r.ao, {}, r.camera,
              r.ao_distance};
      for (size_t i = 0; i < r.depth.size(); ++i) f.normals.emplace_back(r.nx[i], r.ny[i], r.nz[i]);
      report(device, f, blur);
    }
    for (const char* name : {"sphere_on_floor", "crease_box", "pillars_wall"}) {
      const std::string base = (data / "blender" / name).string();
      std::ifstream json_file(base + ".json");
      std::stringstream text;
      text << json_file.rdbuf();
      const ssao::GBuffer g = ssao::readGBuffer(base + ".exr", {});
      const auto truth = ssao::readExrChannels(base + ".exr", {"ViewLayer.AO.R"});
      Frame f{std::string("blender/") + name,
              g.width,
              g.height,
              g.depth,
              {},
              truth.values[0],
              g.normals,
              ssao::cameraFromJson(text.str()),
              nlohmann::json::parse(text.str()).at("ao_distance").get<float>()};
      report(device, f, blur);
    }
  } catch (const std::exception& e) {
    std::cerr << "ssao_accuracy: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
