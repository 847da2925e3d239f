// The frame plan as data: in every mode, each pass reads only images that were uploaded or
// written before it, binds each image as its shape says, and writes none that it reads; the
// result lands in plan.output. A pass descriptor with two images swapped, or a planner line
// with a wrong image, breaks one of these.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "frame/plan.hpp"
#include "ssao/method.hpp"

namespace ssao {
namespace {

struct PlanCase {
  int method, half, optimized, double_depth, normals, hardware_depth;
};

std::string caseName(const ::testing::TestParamInfo<PlanCase>& info) {
  const PlanCase& c = info.param;
  return std::string(methodFor(c.method).spec_name) + (c.half ? "_Half" : "") +
         (c.optimized ? "_Optimized" : "") + (c.double_depth ? "_DoubleDepth" : "") +
         (c.normals ? "_Normals" : "") + (c.hardware_depth ? "_HardwareDepth" : "");
}

std::vector<PlanCase> allCases() {
  std::vector<PlanCase> cases;
  for (const Method& method : methods())
    for (int half : {0, 1})
      for (int optimized : {0, 1})
        for (int dd : {0, 1})
          for (int normals : {0, 1})
            for (int hardware : {0, 1})
              cases.push_back({method.id, half, optimized, dd, normals, hardware});
  return cases;
}

class EveryPlan : public ::testing::TestWithParam<PlanCase> {};

TEST_P(EveryPlan, PassesReadOnlyWhatIsThereAndNeverTheirOwnOutput) {
  const PlanCase& c = GetParam();
  constexpr int kWidth = 33, kHeight = 17;
  const std::vector<float> depth(kWidth * kHeight, 5.0f);
  const std::vector<glm::vec3> normals(kWidth * kHeight, glm::vec3(0, 0, 1));
  FrameInput frame;
  frame.width = kWidth;
  frame.height = kHeight;
  frame.depth = depth.data();
  frame.terrain_depth = c.double_depth ? depth.data() : nullptr;
  frame.normals = c.normals ? normals.data() : nullptr;
  frame.normal_space = NormalSpace::Camera;
  frame.depth_encoding = c.hardware_depth ? DepthEncoding::ReversedZ : DepthEncoding::Linear;
  ConfigVars vars;
  vars.r_ssao_method = c.method;
  vars.r_half_scale_ssao = c.half;
  vars.r_optimized_ssao = c.optimized;
  vars.r_double_depth_ssao = c.double_depth;
  const SSAOSettings& settings = settingsFor(vars);
  const FramePlan plan = planFrame(frame, settings, vars, kWidth, kHeight);
  std::vector<Pass> passes = plan.render;
  for (const Pass& p : planBlur(plan, settings, settings.BlurPassCount)) passes.push_back(p);

  std::set<Image> present = {plan.depth_input};
  EXPECT_EQ(plan.depth_input, c.hardware_depth ? Image::DepthIn : Image::Depth);
  if (plan.upload_normals) present.insert(Image::NormalsIn);
  if (plan.upload_terrain) present.insert(Image::Terrain);
  EXPECT_EQ(plan.upload_normals, c.normals != 0);
  EXPECT_EQ(plan.upload_terrain, c.double_depth != 0);
  for (const Pass& pass : passes) {
    std::set<Image> read, written, updated;
    forEachImage(pass.op, [&](const ImageUse& use) {
      if (use.image == Image::None) return;
      if (use.access != Access::Write) {
        EXPECT_TRUE(present.count(use.image))
            << pass.name << " reads image " << static_cast<int>(use.image) << " before it is made";
        read.insert(use.image);
      }
      if (use.access != Access::Read) written.insert(use.image);
      if (use.access == Access::Update) updated.insert(use.image);
    });
    for (Image w : written) {
      if (!updated.count(w)) {
        EXPECT_FALSE(read.count(w)) << pass.name << " reads what it writes";
      }
      present.insert(w);
    }
    EXPECT_FALSE(written.empty()) << pass.name << " writes nothing";
  }
  EXPECT_TRUE(present.count(plan.output));
  EXPECT_FALSE(passes.empty());
}

INSTANTIATE_TEST_SUITE_P(Plan, EveryPlan, ::testing::ValuesIn(allCases()), caseName);

// The first look (r_ssao_first_look): one ray a pixel over the ray tiles, then the ray casting
// over the tiles near a ray it found blocked, for the base pass and the detail path alike; where
// the rays are few enough that one costs as much as it saves (the optimized pattern's four,
// SSM_GTAO's slices), and when it is off, none.
TEST(FirstLook, LooksBeforeTheRayCastingWhereItPays) {
  constexpr int kWidth = 200, kHeight = 120;
  const std::vector<float> depth(kWidth * kHeight, 5.0f);
  FrameInput frame;
  frame.width = kWidth;
  frame.height = kHeight;
  frame.depth = depth.data();
  auto raycasts = [&](const ConfigVars& vars) {
    std::vector<std::pair<std::string, RaycastOp>> found;
    for (const Pass& pass : planFrame(frame, settingsFor(vars), vars, kWidth, kHeight).render)
      if (const auto* op = std::get_if<RaycastOp>(&pass.op)) found.emplace_back(pass.name, *op);
    return found;
  };
  const ConfigVars defaults;
  const auto looked = raycasts(defaults);
  ASSERT_EQ(looked.size(), 2u);
  EXPECT_EQ(looked[0].first, "look");
  EXPECT_EQ(looked[0].second.params.ray_count, 1);
  EXPECT_EQ(looked[1].first, "raycast");
  EXPECT_EQ(looked[1].second.params.ray_count, rayMarchFor(defaults).ray_count);
  EXPECT_EQ(looked[1].second.tiles, Image::LookTiles);
  EXPECT_EQ(looked[0].second.tiles, Image::RayTiles);  // the look samples what the rays would

  ConfigVars off, optimized, hq;
  off.r_ssao_first_look = 0;
  optimized.r_optimized_ssao = 1;
  hq.r_ssao_method = SSM_HQ;
  EXPECT_EQ(raycasts(off).size(), 1u);
  EXPECT_EQ(raycasts(off)[0].second.tiles, Image::RayTiles);
  ASSERT_LT(rayMarchFor(optimized).ray_count, kFirstLookMinRays);
  EXPECT_EQ(raycasts(optimized).size(), 1u);
  EXPECT_EQ(raycasts(hq).front().first, "look");
  // HQ's detail path looks first too (its eight rays), over its own ray tiles.
  const FramePlan hq_plan = planFrame(frame, settingsFor(hq), hq, kWidth, kHeight);
  bool detail_looked = false;
  for (const Pass& pass : hq_plan.render) {
    if (const auto* op = std::get_if<RaycastOp>(&pass.op);
        op && std::string(pass.name) == "detail_look") {
      EXPECT_EQ(op->params.ray_count, 1);
      EXPECT_EQ(op->tiles, Image::DetailRayTiles);
      detail_looked = true;
    }
    if (const auto* op = std::get_if<DetailOp>(&pass.op)) {
      EXPECT_EQ(op->tiles, Image::DetailLookTiles);
    }
  }
  EXPECT_TRUE(detail_looked);
}

// Every image has its row, and the half-resolution ones are the Half* and terrain images.
TEST(ImageShapes, NormalsHaveThreeChannelsTheBlockSummariesTheirsAndTheRestOne) {
  for (int i = 0; i < static_cast<int>(Image::Count); ++i) {
    const Image image = static_cast<Image>(i);
    const bool normals = image == Image::NormalsIn || image == Image::Normals ||
                         image == Image::HalfNormalsIn || image == Image::HalfNormals;
    const int channels = normals                        ? 3
                         : image == Image::PlaneColumns ? SSAO_PLANE_COLUMN_CHANNELS
                         : image == Image::BlockPlanes  ? SSAO_PLANE_CHANNELS
                                                        : 1;
    EXPECT_EQ(imageShape(image).channels, channels) << i;
  }
}

}  // namespace
}  // namespace ssao
