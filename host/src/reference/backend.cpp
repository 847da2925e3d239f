// The frame's passes on the scalar C++ reference: one host array per image. Timings are host
// wall-clock milliseconds.
#include "frame/backend.hpp"

#include <chrono>
#include <vector>

#include "reference/kernels.hpp"

namespace ssao {
namespace {

class ReferenceBackend final : public Backend {
 public:
  void begin(const FramePlan& plan) override {
    full_pixels_ = static_cast<size_t>(plan.full.width) * plan.full.height;
    half_pixels_ = static_cast<size_t>(plan.half.width) * plan.half.height;
    ms_.clear();
  }

  void upload(Image image, const float* values) override {
    floats(image).assign(values, values + pixels(image));
  }

  void uploadNormals(Image image, const glm::vec3* normals) override {
    vectors(image).assign(normals, normals + pixels(image));
  }

  void run(const Pass& pass) override {
    const auto start = std::chrono::steady_clock::now();
    std::visit([this](const auto& op) { compute(op); }, pass.op);
    const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
    ms_.push_back(ms.count());
  }

  std::vector<float> download(Image image) override { return floats(image); }
  std::vector<double> milliseconds() override { return ms_; }
  std::string name() const override { return "reference (scalar C++)"; }
  bool deviceTiming() const override { return false; }

 private:
  void compute(const NormalsOp& op) {
    reference::normals(op.params, f(op.depth), optionalVectors(op.normals_in), v(op.out));
  }
  void compute(const RaycastOp& op) {
    reference::raycast(op.params, f(op.depth), v(op.normals), f(op.ao));
  }
  void compute(const GtaoOp& op) {
    reference::gtao(op.params, f(op.depth), v(op.normals), f(op.ao));
  }
  void compute(const DetailOp& op) {
    reference::detail(op.params, f(op.depth), v(op.normals), f(op.ao));
  }
  void compute(const BlurOp& op) {
    reference::blur(op.params, f(op.ao_in), f(op.depth), f(op.ao_out));
  }
  void compute(const DownsampleOp& op) {
    reference::downsample(op.params, f(op.depth), optionalVectors(op.normals_in), f(op.half_depth),
                          v(op.half_normals));
  }
  void compute(const UpsampleOp& op) {
    reference::upsample(op.params, f(op.half_ao), f(op.half_depth), f(op.depth), f(op.ao));
  }
  void compute(const TerrainDownsampleOp& op) {
    reference::terrainDownsample(op.params, f(op.terrain), f(op.half_terrain));
  }
  void compute(const TerrainBlurOp& op) { reference::terrainBlur(op.params, f(op.in), f(op.out)); }
  void compute(const TerrainAoDownOp& op) {
    reference::terrainAoDown(op.params, f(op.depth), f(op.terrain), f(op.ao), f(op.half_geometry),
                             f(op.half_ao));
  }
  void compute(const TerrainAoBlurOp& op) {
    reference::terrainAoBlur(op.params, f(op.geometry), f(op.ao_in), f(op.ao_base), f(op.out));
  }
  void compute(const TerrainAoUpOp& op) {
    reference::terrainAoUp(op.params, f(op.depth), f(op.terrain), f(op.half_change), f(op.ao_in),
                           f(op.ao_out));
  }
  void compute(const CombineTerrainOp& op) {
    reference::combineTerrain(op.params, f(op.depth), f(op.terrain), f(op.terrain_smooth),
                              f(op.combined), optionalVectors(op.normals));
  }

  size_t pixels(Image image) const { return imageShape(image).half ? half_pixels_ : full_pixels_; }
  // The image's storage at its current size (new images start as 0, or as zero vectors).
  std::vector<float>& floats(Image image) {
    std::vector<float>& data = floats_[static_cast<size_t>(image)];
    data.resize(pixels(image));
    return data;
  }
  std::vector<glm::vec3>& vectors(Image image) {
    std::vector<glm::vec3>& data = vectors_[static_cast<size_t>(image)];
    data.resize(pixels(image));
    return data;
  }
  float* f(Image image) { return floats(image).data(); }
  glm::vec3* v(Image image) { return vectors(image).data(); }
  glm::vec3* optionalVectors(Image image) { return image == Image::None ? nullptr : v(image); }

  size_t full_pixels_ = 0, half_pixels_ = 0;
  std::vector<float> floats_[static_cast<size_t>(Image::Count)];
  std::vector<glm::vec3> vectors_[static_cast<size_t>(Image::Count)];
  std::vector<double> ms_;
};

}  // namespace

std::unique_ptr<Backend> makeReferenceBackend() {
  return std::make_unique<ReferenceBackend>();
}

}  // namespace ssao
