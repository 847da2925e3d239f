// Temporal stability: the camera moves past a static scene over 32 frames, each ray traced with
// its ground truth (64 spp, the same per-pixel random numbers every frame, so the truth's own
// change is the scene's, not fresh noise). On the pixels that are interior in two consecutive
// frames: the frame-to-frame change of the AO, and of its error (AO - truth), over the truth's
// own change. 1 is as steady as the truth; screen-locked noise that swims over a moving surface,
// or flicker, makes it larger. stairs slides sideways 0.4 and 3 px a frame and orbits slowly;
// stability/bumpy_terrain (a surface of small bumps) orbits slowly, where noise swims if anywhere.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

constexpr int kFrames = 32;
constexpr int kWidth = 320, kHeight = 180, kSpp = 64;

struct Motion {
  const char* scene;
  bool orbit;    // about the point under the centre pixel, around world Y; else a slide
  float amount;  // slide: pixels a frame at the centre pixel's depth; orbit: degrees a frame
};

std::string motionKey(const Motion& m, int frame) {
  return std::string(m.scene) + (m.orbit ? "/orbit" : "/slide") + std::to_string(m.amount) + "/" +
         std::to_string(frame);
}

std::vector<const Frame*> motionFrames(Context& context, const Motion& m) {
  const Scene scene = loadSuiteScene(m.scene);
  const Frame& first =
      context.frame(motionKey(m, 0), [&] { return renderFrame(scene, kWidth, kHeight, kSpp); });
  const glm::mat4 base = scene.camera.cam_to_world;
  const float centre_depth = first.render.depth[(kHeight / 2) * kWidth + kWidth / 2];
  const glm::vec3 position(base[3]), right(base[0]), forward(-base[2]);
  const glm::vec3 pivot = position + forward * centre_depth;
  const float pixel =
      2.0f * centre_depth * std::tan(glm::radians(scene.camera.fov_x_deg) / 2) / kWidth;
  std::vector<const Frame*> frames{&first};
  for (int t = 1; t < kFrames; ++t)
    frames.push_back(&context.frame(motionKey(m, t), [&] {
      Scene moved = scene;
      glm::mat4 motion(1.0f);
      if (m.orbit) {
        motion = glm::translate(glm::mat4(1.0f), pivot) *
                 glm::rotate(glm::mat4(1.0f), glm::radians(m.amount * t), glm::vec3(0, 1, 0)) *
                 glm::translate(glm::mat4(1.0f), -pivot);
      } else {
        motion = glm::translate(glm::mat4(1.0f), right * (m.amount * pixel * t));
      }
      moved.camera.cam_to_world = motion * base;
      return renderFrame(moved, kWidth, kHeight, kSpp);
    }));
  return frames;
}

struct Change {
  double ao = 0, error = 0, truth = 0;  // sums of |frame-to-frame change| over the pixels
};

Change measureChange(Context& context, const Mode& mode, const Motion& m) {
  const std::vector<const Frame*> frames = motionFrames(context, m);
  Change c;
  std::vector<float> previous_ao;
  Mask previous_interior;
  for (size_t t = 0; t < frames.size(); ++t) {
    const Frame& f = *frames[t];
    std::vector<float> ao = context.run(f, mode);
    Mask interior = interiorMask(f);
    if (t > 0) {
      const std::vector<float>& truth = f.render.ao;
      const std::vector<float>& previous_truth = frames[t - 1]->render.ao;
      for (size_t i = 0; i < ao.size(); ++i) {
        if (!interior[i] || !previous_interior[i]) continue;
        const double d_ao = ao[i] - previous_ao[i], d_truth = truth[i] - previous_truth[i];
        c.ao += std::abs(d_ao);
        c.truth += std::abs(d_truth);
        c.error += std::abs(d_ao - d_truth);
      }
    }
    previous_ao = std::move(ao);
    previous_interior = std::move(interior);
  }
  return c;
}

// Both figures of a motion come from one pass over its frames (a process has one Context).
const Change& change(Context& context, const Mode& mode, const Motion& m) {
  static std::map<std::string, Change> measured;
  const std::string key = mode.name + "|" + motionKey(m, 0);
  auto it = measured.find(key);
  if (it == measured.end()) it = measured.emplace(key, measureChange(context, mode, m)).first;
  return it->second;
}

// Thresholds, in the order of the columns (SSM_DEFAULT, SSM_HQ, SSM_GTAO, half scale,
// optimized, no blur[, double depth]): for the AO's change, then for its error's.
struct MotionLimits {
  std::vector<double> change, error;
};

std::vector<Limit> limits(const std::vector<double>& t) {
  std::vector<Limit> l = everyMode(t[0], t[1], t[2], t[3], t[4], t[5]);
  if (t.size() > 6) l.push_back({"double depth", t[6]});
  return l;
}

std::vector<Case> motionCases(const std::string& name, const Motion& m, const MotionLimits& t,
                              const char* note = "") {
  return {
      {SSAO_STABILITY_GROUP, name, "mean |ΔAO| / mean |Δtruth|", Bound::AtMost, limits(t.change),
       [=](Context& c, const Mode& mode) {
         const Change& ch = change(c, mode, m);
         return ch.ao / ch.truth;
       },
       note},
      {SSAO_STABILITY_GROUP, name, "mean |Δ(AO − truth)| / mean |Δtruth|", Bound::AtMost,
       limits(t.error),
       [=](Context& c, const Mode& mode) {
         const Change& ch = change(c, mode, m);
         return ch.error / ch.truth;
       }},
  };
}

}  // namespace

// Thresholds about 15 % over the figures measured (docs/ROBUSTNESS.md, the stability table). The
// truth's own change at 64 spp is within 1 % of its change at 256 spp on stairs and 12 % above it
// on bumpy_terrain (its noise), which lowers the terrain's ratios by as much.
std::vector<Case> temporalCases() {
  std::vector<Case> cases;
  for (auto&& list :
       {motionCases("stairs, 0.4 px/frame", {"stairs", false, 0.4f},
                    {{1.1, 0.87, 0.83, 1.35, 1.3, 1.45}, {1.7, 1.6, 1.55, 2.0, 1.85, 2.15}},
                    "the AO changes from frame to frame more than the truth does at half "
                    "scale, with the optimized pattern and without the blur (screen-locked "
                    "noise over a moving image), and its error changes more than the truth "
                    "in every mode but at few-pixel steps"),
        motionCases("stairs, 3 px/frame", {"stairs", false, 3.0f},
                    {{0.95, 0.82, 0.75, 0.83, 0.97, 1.25}, {0.8, 0.81, 0.86, 0.95, 0.82, 1.4}}),
        motionCases("stairs, orbit 0.05°/frame", {"stairs", true, 0.05f},
                    {{1.55, 1.2, 0.95, 2.1, 1.8, 1.55}, {2.55, 2.25, 2.0, 3.1, 2.75, 2.4}},
                    "a slow orbit is the hardest motion: the half-scale AO changes most"),
        motionCases(
            "bumpy_terrain, orbit 0.05°/frame", {"stability/bumpy_terrain", true, 0.05f},
            {{0.85, 0.46, 0.52, 1.1, 1.1, 1.42, 0.45}, {1.77, 1.5, 1.52, 2.0, 2.0, 2.35, 1.5}},
            "over a bumpy surface the unblurred AO swims (its change above the "
            "truth's); double depth keeps this relief, which is real at the AO radius, and "
            "its AO blur along the terrain makes it the steadiest mode")})
    cases.insert(cases.end(), list.begin(), list.end());
  return cases;
}

}  // namespace ssao::stability
