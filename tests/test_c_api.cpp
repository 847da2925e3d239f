// The C API (ssao/ssao.h) against the C++ one it wraps: the same AO for the same frame and
// settings, hardware depth encodings giving the linear depth's AO, and errors as return values
// with a message naming the setting, the effect left as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/method.hpp"
#include "ssao/ssao.h"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

constexpr int kW = 48, kH = 32;

// The device the tests use, as the C API names it.
const char* selector() {
  const char* s = std::getenv("SSAO_DEVICE");
  return s ? s : "";
}

struct Handles {
  ssao_device device = nullptr;
  ssao_effect effect = nullptr;
  explicit Handles(const char* sel) {
    device = ssao_device_new(sel);
    EXPECT_NE(device, nullptr) << ssao_last_error();
    effect = ssao_effect_new(device, kW, kH);
    EXPECT_NE(effect, nullptr) << ssao_last_error();
  }
  ~Handles() {
    ssao_effect_release(effect);
    ssao_device_release(device);
  }
};

std::vector<float> cppAo(bool reference, const std::vector<float>& depth,
                         const std::vector<glm::vec3>* normals, const EffectConfig& config,
                         const Camera& camera, unsigned seed) {
  std::unique_ptr<Device> device;
  std::unique_ptr<SSAOEffect> effect;
  if (reference) {
    effect = makeReferenceEffect(kW, kH);
  } else {
    device = std::make_unique<Device>(selector());
    effect = makeOpenCLEffect(*device, kW, kH);
  }
  FrameInput frame;
  frame.width = kW;
  frame.height = kH;
  frame.depth = depth.data();
  frame.normals = normals ? normals->data() : nullptr;
  frame.normal_space = NormalSpace::Camera;
  frame.camera = camera;
  frame.seed = seed;
  effect->RenderSSAOEffect(frame, config.settings, config.vars);
  effect->BlurSSAO(config.settings);
  return effect->ao();
}

TEST(CApi, SameAoAsTheCppApiOnEveryDeviceKind) {
  const auto depth = structuredRandomDepth(kW, kH, 5);
  const auto normals = randomNormals(kW, kH, 6);
  for (const bool reference : {false, true}) {
    Handles h(reference ? "reference" : selector());
    ASSERT_EQ(ssao_effect_set(h.effect, "preset", "hq"), 0) << ssao_last_error();
    ASSERT_EQ(ssao_effect_set(h.effect, "r_half_scale_ssao", "1"), 0) << ssao_last_error();
    ASSERT_EQ(ssao_effect_set(h.effect, "Radius", "0.7"), 0) << ssao_last_error();
    ASSERT_EQ(ssao_effect_set(h.effect, "seed", "42"), 0) << ssao_last_error();
    const float rows[16] = {1, 0, 0, 0.5f, 0, 1, 0, 2, 0, 0, 1, -1, 0, 0, 0, 1};
    ASSERT_EQ(ssao_effect_set_camera(h.effect, 50.0f, 0.1f, 100.0f, rows), 0);
    std::vector<float> got(kW * kH, -1.0f);
    ASSERT_EQ(ssao_render_host(h.effect, depth.data(), &normals[0].x, got.data()), 0)
        << ssao_last_error();
    EXPECT_STREQ(ssao_last_error(), "");

    Camera camera;
    camera.fov_x_deg = 50.0f;
    camera.near_clip = 0.1f;
    camera.far_clip = 100.0f;
    camera.cam_to_world[3] = glm::vec4(0.5f, 2.0f, -1.0f, 1.0f);  // the last column of rows
    const EffectConfig config = configure("hq", {{"r_half_scale_ssao", "1"}, {"Radius", "0.7"}});
    EXPECT_EQ(got, cppAo(reference, depth, &normals, config, camera, 42)) << reference;
  }
}

TEST(CApi, HardwareDepthGivesTheLinearDepthsAo) {
  const float near_z = 0.5f, far_z = 50.0f;
  auto depth = structuredRandomDepth(kW, kH, 9);
  for (float& d : depth)
    if (!(d > near_z && d < far_z)) d = far_z;  // sky at the far plane
  std::vector<float> zero_to_one(depth.size()), reversed(depth.size());
  for (size_t i = 0; i < depth.size(); ++i) {
    // D3D-style [0, 1]: d = far (z - near) / (z (far - near)); reversed Z is 1 - d.
    const double z = depth[i];
    const double d = depth[i] >= far_z ? 1.0 : far_z * (z - near_z) / (z * (far_z - near_z));
    zero_to_one[i] = static_cast<float>(d);
    reversed[i] = static_cast<float>(1.0 - d);
  }
  Handles h(selector());
  ASSERT_EQ(ssao_effect_set_camera(h.effect, 60.0f, near_z, far_z, nullptr), 0);
  ASSERT_EQ(ssao_effect_set(h.effect, "BlurPassCount", "0"), 0);  // a flipped ray stays one pixel
  std::vector<float> linear_ao(depth.size()), ao(depth.size());
  std::vector<float> linear_input = depth;
  for (float& d : linear_input)
    if (d >= far_z) d = INFINITY;
  ASSERT_EQ(ssao_render_host(h.effect, linear_input.data(), nullptr, linear_ao.data()), 0);
  for (const auto& [name, input] :
       {std::pair{"zero_to_one", &zero_to_one}, std::pair{"reversed_z", &reversed}}) {
    ASSERT_EQ(ssao_effect_set(h.effect, "depth_encoding", name), 0) << ssao_last_error();
    ASSERT_EQ(ssao_render_host(h.effect, input->data(), nullptr, ao.data()), 0);
    // Linearised to float rounding: a step on a threshold may flip a ray on a few pixels.
    int differing = 0;
    for (size_t i = 0; i < ao.size(); ++i) {
      if (std::fabs(ao[i] - linear_ao[i]) > 1e-4f) ++differing;
      if (depth[i] >= far_z) {
        EXPECT_EQ(ao[i], 1.0f) << name << " sky pixel " << i;
      }
    }
    EXPECT_LE(differing, static_cast<int>(ao.size() / 100)) << name;
  }
}

TEST(CApi, ErrorsNameTheSettingAndLeaveTheEffectAsItWas) {
  const auto depth = structuredRandomDepth(kW, kH, 3);
  Handles h("reference");
  std::vector<float> before(kW * kH), after(kW * kH);
  ASSERT_EQ(ssao_render_host(h.effect, depth.data(), nullptr, before.data()), 0);
  const std::pair<const char*, const char*> bad[] = {
      {"Radius", "-1"},           {"Radius", "x"},        {"NoSuchSetting", "1"},
      {"preset", "ultra"},        {"r_ssao_method", "9"}, {"seed", "-3"},
      {"normal_space", "screen"}, {"sky_depth", "0"},     {"depth_encoding", "log"}};
  for (const auto& [name, value] : bad) {
    EXPECT_NE(ssao_effect_set(h.effect, name, value), 0) << name << " = " << value;
    EXPECT_NE(std::string(ssao_last_error()).find(name), std::string::npos)
        << name << ": " << ssao_last_error();
  }
  EXPECT_NE(ssao_effect_set_camera(h.effect, 0.0f, 0.1f, 10.0f, nullptr), 0);
  EXPECT_NE(std::string(ssao_last_error()).find("fov"), std::string::npos);
  EXPECT_NE(ssao_effect_set_camera(h.effect, 60.0f, 1.0f, 0.5f, nullptr), 0);
  ASSERT_EQ(ssao_render_host(h.effect, depth.data(), nullptr, after.data()), 0);
  EXPECT_EQ(before, after);

  // NULL handles and buffers, sizes and devices: errors, not crashes.
  EXPECT_NE(ssao_render_host(h.effect, nullptr, nullptr, after.data()), 0);
  EXPECT_NE(std::string(ssao_last_error()).find("depth"), std::string::npos);
  EXPECT_NE(ssao_render_host(nullptr, depth.data(), nullptr, after.data()), 0);
  EXPECT_NE(ssao_effect_set(h.effect, nullptr, "1"), 0);
  EXPECT_EQ(ssao_effect_new(h.device, 0, 10), nullptr);
  EXPECT_NE(std::string(ssao_last_error()).find("0x10"), std::string::npos) << ssao_last_error();
  EXPECT_EQ(ssao_effect_new(nullptr, 10, 10), nullptr);
  EXPECT_EQ(ssao_device_new("no such device anywhere"), nullptr);
  EXPECT_NE(std::string(ssao_last_error()), "");
  ssao_effect_release(nullptr);
  ssao_device_release(nullptr);
}

}  // namespace
}  // namespace ssao::testing
