#include "ssao/settings.hpp"

#include <cmath>
#include <sstream>

#include "config/parse_number.hpp"
#include "ssao/error.hpp"

namespace ssao {

// Default: physical (neutral tone) AO within one world unit, with a radius that grows slowly
// beyond 20 units so distant geometry keeps some shading, one light blur pass.
const SSAOSettings kDefaultSSAOSettings = {
    /*Radius=*/1.0f,
    /*DepthRange=*/1.0f,
    /*Brightness=*/1.0f,
    /*Contrast=*/1.0f,
    /*BlurDepthSensitivity=*/40.0f,
    /*BlurStrength=*/1.0f,
    /*RadiusExpandStart=*/20.0f,
    /*RadiusExpandCoef=*/0.05f,
    /*DetailPathEnable=*/0,
    /*DetailStrength=*/0.5f,
    /*DetailRadius=*/0.25f,
    /*DetailDepthRange=*/1.0f,
    /*DetailRadiusExpandStart=*/20.0f,
    /*DetailRadiusExpandCoef=*/0.05f,
    /*DetailFadeOut=*/0.05f,
    /*BlurTapCount=*/4,
    /*BlurPassCount=*/1,
};

// HQ: the same look, with the detail path on and a wider, two-pass blur (SSM_HQ also casts more
// rays; see method.cpp).
const SSAOSettings kHQSSAOSettings = {
    /*Radius=*/1.0f,
    /*DepthRange=*/1.0f,
    /*Brightness=*/1.0f,
    /*Contrast=*/1.0f,
    /*BlurDepthSensitivity=*/40.0f,
    /*BlurStrength=*/1.0f,
    /*RadiusExpandStart=*/20.0f,
    /*RadiusExpandCoef=*/0.05f,
    /*DetailPathEnable=*/1,
    /*DetailStrength=*/0.5f,
    /*DetailRadius=*/0.25f,
    /*DetailDepthRange=*/1.0f,
    /*DetailRadiusExpandStart=*/20.0f,
    /*DetailRadiusExpandCoef=*/0.05f,
    /*DetailFadeOut=*/0.05f,
    /*BlurTapCount=*/6,
    /*BlurPassCount=*/2,
};

SSAOSettings neutralSSAOSettings(float radius, const SSAOSettings& instance) {
  SSAOSettings s = kDefaultSSAOSettings;
  s.DetailPathEnable = instance.DetailPathEnable;
  s.DetailStrength = instance.DetailStrength;
  s.DetailRadius = instance.DetailRadius;
  s.DetailFadeOut = instance.DetailFadeOut;
  s.Radius = radius;
  s.DepthRange = 1.0f;
  s.Brightness = 1.0f;
  s.Contrast = 1.0f;
  s.RadiusExpandCoef = 0.0f;
  s.BlurPassCount = 0;
  return s;
}

SSAOSettings withBlurOf(SSAOSettings settings, const SSAOSettings& instance) {
  settings.BlurPassCount = instance.BlurPassCount;
  settings.BlurTapCount = instance.BlurTapCount;
  settings.BlurDepthSensitivity = instance.BlurDepthSensitivity;
  return settings;
}

namespace {

// One row per field: its name, where it lives, and its documented range.
struct FieldSpec {
  const char* name;
  float SSAOSettings::*real;
  int SSAOSettings::*integer;
  double min, max;
  bool min_exclusive;
};

constexpr double kHuge = 1e6;

const FieldSpec kFields[] = {
    {"Radius", &SSAOSettings::Radius, nullptr, 0, kHuge, true},
    {"DepthRange", &SSAOSettings::DepthRange, nullptr, 0, 100, true},
    {"Brightness", &SSAOSettings::Brightness, nullptr, 0, 10, false},
    {"Contrast", &SSAOSettings::Contrast, nullptr, 0, 10, true},
    {"BlurDepthSensitivity", &SSAOSettings::BlurDepthSensitivity, nullptr, 0, kHuge, false},
    {"BlurStrength", &SSAOSettings::BlurStrength, nullptr, 0, 1, false},
    {"RadiusExpandStart", &SSAOSettings::RadiusExpandStart, nullptr, 0, 1e9, false},
    {"RadiusExpandCoef", &SSAOSettings::RadiusExpandCoef, nullptr, 0, 100, false},
    {"DetailPathEnable", nullptr, &SSAOSettings::DetailPathEnable, 0, 1, false},
    {"DetailStrength", &SSAOSettings::DetailStrength, nullptr, 0, 1, false},
    {"DetailRadius", &SSAOSettings::DetailRadius, nullptr, 0, kHuge, true},
    {"DetailDepthRange", &SSAOSettings::DetailDepthRange, nullptr, 0, 100, true},
    {"DetailRadiusExpandStart", &SSAOSettings::DetailRadiusExpandStart, nullptr, 0, 1e9, false},
    {"DetailRadiusExpandCoef", &SSAOSettings::DetailRadiusExpandCoef, nullptr, 0, 100, false},
    {"DetailFadeOut", &SSAOSettings::DetailFadeOut, nullptr, 0, kHuge, false},
    {"BlurTapCount", nullptr, &SSAOSettings::BlurTapCount, 1, kMaxBlurTapCount, false},
    {"BlurPassCount", nullptr, &SSAOSettings::BlurPassCount, 0, kMaxBlurPassCount, false},
};
static_assert(sizeof(kFields) / sizeof(kFields[0]) == 17, "the specification has 17 fields");

double valueOf(const SSAOSettings& s, const FieldSpec& f) {
  return f.real ? static_cast<double>(s.*f.real) : static_cast<double>(s.*f.integer);
}

std::string rangeText(const FieldSpec& f) {
  std::ostringstream out;
  out << (f.min_exclusive ? "(" : "[") << f.min << ", " << f.max << "]";
  return out.str();
}

void checkRange(const FieldSpec& f, double v) {
  const bool ok = std::isfinite(v) && (f.min_exclusive ? v > f.min : v >= f.min) && v <= f.max;
  if (!ok) {
    std::ostringstream msg;
    msg << "SSAOSettings." << f.name << " = " << v << " is outside " << rangeText(f);
    throw Error(msg.str());
  }
}

}  // namespace

void validate(const SSAOSettings& settings) {
  for (const FieldSpec& f : kFields) checkRange(f, valueOf(settings, f));
}

bool setSettingsField(SSAOSettings& settings, const std::string& name, const std::string& value) {
  for (const FieldSpec& f : kFields) {
    if (name != f.name) continue;
    const std::string what = std::string("SSAOSettings.") + f.name;
    if (f.real) {
      // The range holds for the float kept: 1e-50 is 0 as a float.
      const float v = static_cast<float>(parseReal(value, what));
      checkRange(f, v);
      settings.*f.real = v;
    } else {
      const long v = parseInteger(value, what);
      checkRange(f, static_cast<double>(v));
      settings.*f.integer = static_cast<int>(v);
    }
    return true;
  }
  return false;
}

std::vector<SettingsFieldValue> settingsFields(const SSAOSettings& settings) {
  std::vector<SettingsFieldValue> out;
  for (const FieldSpec& f : kFields) out.push_back({f.name, valueOf(settings, f)});
  return out;
}

}  // namespace ssao
