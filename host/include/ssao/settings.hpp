#pragma once
#include <string>
#include <vector>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// Parameters of the SSAO effect, one set per rendering method (see r_ssao_method).
// Field names are the specification's. Units: world units for radii and depths.
struct SSAOSettings {
  float Radius;      // hemisphere radius within which rays are cast
  float DepthRange;  // scale of the hemisphere along camera Z (1 = a sphere)
  float Brightness;  // out = clamp(Brightness * visibility^Contrast, 0, 1)
  float Contrast;
  float BlurDepthSensitivity;  // larger: closer depths are needed for blurring to occur
  float BlurStrength;          // 0..1: mix between unblurred and blurred, per pass
  float RadiusExpandStart;     // screen depth at which the radius starts to grow
  float RadiusExpandCoef;      // radius *= 1 + coef * max(0, depth - RadiusExpandStart)
  int DetailPathEnable;        // SSM_HQ only: additional ray casting with Detail* settings
  float DetailStrength;        // amount of detail shadowing mixed in
  float DetailRadius;
  float DetailDepthRange;
  float DetailRadiusExpandStart;
  float DetailRadiusExpandCoef;
  float DetailFadeOut;  // decay of detail shadowing with distance
  int BlurTapCount;     // taps on each side of the centre, per 1-D blur pass
  int BlurPassCount;    // horizontal+vertical passes (0 = no blur)
};

// The Default and HQ instances (values and rationale in settings.cpp and the README).
extern const SSAOSettings kDefaultSSAOSettings;
extern const SSAOSettings kHQSSAOSettings;

// Settings under which the raw output estimates physical ambient visibility within `radius`
// (Brightness = Contrast = DepthRange = 1, no radius expansion, no blur), with the detail path
// of `instance` (DetailPathEnable, DetailStrength, DetailRadius, DetailFadeOut) on top.
SSAOSettings neutralSSAOSettings(float radius, const SSAOSettings& instance = kDefaultSSAOSettings);
// `settings` with the blur of `instance` (BlurPassCount, BlurTapCount, BlurDepthSensitivity):
// neutral settings blurred as a preset blurs.
SSAOSettings withBlurOf(SSAOSettings settings, const SSAOSettings& instance);

constexpr int kMaxBlurTapCount = 16;
constexpr int kMaxBlurPassCount = 8;

// Throws ssao::Error naming the first field outside its documented range.
void validate(const SSAOSettings& settings);

// Access by the field's specification name, for --set and reports. Returns false when `name`
// is not a field; throws ssao::Error when the value does not parse or is out of range.
bool setSettingsField(SSAOSettings& settings, const std::string& name, const std::string& value);

struct SettingsFieldValue {
  std::string name;
  double value;
};
std::vector<SettingsFieldValue> settingsFields(const SSAOSettings& settings);

}  // namespace ssao
SSAO_PUBLIC_END
