// `ssao scene SCENE.json -o OUT.exr`: ray traces an analytic scene into a G-buffer EXR with its
// ground-truth AO, and writes the camera JSON beside it so that `ssao render OUT.exr` works.
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "options.hpp"
#include "output_files.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"

namespace ssao::cli {
namespace {

struct SceneOptions {
  std::string input, output;
  SceneRenderOptions render;
  bool help = false;
};

SceneOptions parseSceneOptions(const Args& args) {
  SceneOptions o;
  o.render.progress = ::isatty(STDERR_FILENO) != 0;
  for (ArgCursor arg(args); arg.next();) {
    const std::string& a = arg.current();
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "-o" || a == "--output") {
      o.output = arg.value();
    } else if (a == "--width") {
      o.render.width = static_cast<int>(integerOption(a, arg.value(), 1, kMaxImageSide));
    } else if (a == "--height") {
      o.render.height = static_cast<int>(integerOption(a, arg.value(), 1, kMaxImageSide));
    } else if (a == "--spp") {
      o.render.spp = static_cast<int>(integerOption(a, arg.value(), 1, 1 << 20));
    } else if (a == "--seed") {
      o.render.seed = static_cast<unsigned>(integerOption(a, arg.value(), 0, 0xffffffffL));
    } else if (a == "--threads") {
      o.render.threads = static_cast<int>(integerOption(a, arg.value(), 1, 1024));
    } else if (a == "--progress") {
      o.render.progress = true;
    } else {
      arg.positional(&o.input);
    }
  }
  if (o.help) return o;
  if (o.input.empty()) throw UsageError("scene needs a scene file (SCENE.json)");
  if (o.output.empty()) throw UsageError("scene needs -o OUT.exr");
  return o;
}

// OUT.json beside OUT.exr: where `ssao render` looks for the camera first.
std::string cameraPathFor(const std::string& output) {
  std::string extension = std::filesystem::path(output).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const size_t keep = extension == ".exr" ? output.size() - extension.size() : output.size();
  return output.substr(0, keep) + ".json";
}

}  // namespace

int sceneCommand(const Args& args) {
  const SceneOptions o = parseSceneOptions(args);
  if (o.help) {
    std::cout << kSceneUsage;
    return 0;
  }
  const std::string camera_path = cameraPathFor(o.output);
  if (samePath(o.output, o.input))
    throw Error("refusing to write over the scene file '" + o.input + "'");
  if (samePath(camera_path, o.input))
    throw Error("the camera JSON '" + camera_path +
                "' would overwrite the scene file: " + "choose another output name");
  checkDestination(o.output);
  if (!isDeviceOrFifo(o.output)) checkDestination(camera_path);

  const Scene scene = loadScene(o.input);
  for (const SceneMesh& mesh : scene.meshes)
    for (const std::string& out : {o.output, camera_path})
      if (samePath(out, mesh.path))
        throw Error("refusing to write over the mesh file '" + mesh.path + "'");
  const SceneRender render = renderScene(scene, o.render);

  StagedOutputs outputs;
  outputs.write(o.output, [&](const std::string& path) { writeSceneExr(path, render); });
  // A device or a FIFO has no "beside": the camera is in the EXR's Note attribute anyway.
  if (!isDeviceOrFifo(o.output))
    outputs.write(camera_path,
                  [&](const std::string& path) { writeText(path, sceneCameraJson(render)); });
  outputs.commit();

  std::printf("%s: %dx%d, %d spp, %.2f s, %.1f Mrays/s -> %s\n", o.input.c_str(), render.width,
              render.height, render.spp, render.seconds, render.rays_per_second * 1e-6,
              o.output.c_str());
  return 0;
}

}  // namespace ssao::cli
