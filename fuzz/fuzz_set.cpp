// --set NAME=VALUE: the bytes split at the first '=' as the command line does, through
// configure() and through setSettingsField / setConfigVar alone. A name and value they accept
// must leave settings and variables that every later stage accepts too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace {

void checkVars(const ssao::ConfigVars& vars) {
  ssao::fuzz::mustSucceed("the frame's sampling", [&] {
    ssao::settingsFor(vars);
    if (ssao::methodFor(vars.r_ssao_method).algorithm == ssao::Algorithm::Horizon) {
      ssao::validate(ssao::horizonSearchFor(vars));
    } else {
      ssao::validate(ssao::rayMarchFor(vars));
      const ssao::RayMarch detail = ssao::detailRayMarchFor(vars);
      if (detail.ray_count > 0) ssao::validate(detail);
    }
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ssao;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t eq = text.find('=');
  const std::string name = text.substr(0, eq);
  const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);

  try {
    const EffectConfig config = configure("", {{name, value}});
    fuzz::mustSucceed("validating configure's settings", [&] { validate(config.settings); });
    checkVars(config.vars);
  } catch (const Error&) {
  }

  SSAOSettings settings = kDefaultSSAOSettings;
  try {
    if (setSettingsField(settings, name, value))
      fuzz::mustSucceed("validating set settings", [&] { validate(settings); });
  } catch (const Error&) {
  }

  ConfigVars vars;
  try {
    if (setConfigVar(vars, name, value)) checkVars(vars);
  } catch (const Error&) {
  }
  return 0;
}
