// `ssao compare CAND.exr REF.exr`: accuracy of an AO image against a ground truth, on the
// pixels that show geometry, split into interior and silhouette pixels (see ssao/compare.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "output_files.hpp"
#include "ssao/compare.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/png_io.hpp"

namespace ssao::cli {
namespace {

constexpr char kCompareSynopsis[] =
    "usage: ssao compare CAND.exr REF.exr [--cand-channel NAME] [--ref-channel NAME]"
    " [--depth-channel NAME] [--sky-depth D] [--diff FILE.exr] [--diff-png FILE.png] [--json]";

// Looked for in this order when not named. The candidate written by `ssao render` has only Y;
// the reference is a ground-truth render (AO.Y) or a Blender multilayer file.
constexpr const char* kReferenceChannels[] = {"AO.Y", "ViewLayer.AO.R"};

struct CompareArgs {
  std::string candidate, reference;
  std::string cand_channel = "Y";
  std::string ref_channel, depth_channel;  // empty: detect
  std::string diff, diff_png;
  bool json = false;
  bool help = false;
  CompareOptions options;
};

CompareArgs parseCompareArgs(const Args& args) {
  CompareArgs o;
  std::vector<std::string> positional;
  for (ArgCursor arg(args); arg.next();) {
    const std::string& a = arg.current();
    if (a == "-h" || a == "--help") {
      o.help = true;
      return o;
    }
    // An empty name would silently mean "detect" for the reference and depth.
    auto channel = [&]() -> const std::string& {
      const std::string& v = arg.value();
      if (v.empty()) throw UsageError(a + " needs a non-empty channel name");
      return v;
    };
    if (a == "--cand-channel") {
      o.cand_channel = channel();
    } else if (a == "--ref-channel") {
      o.ref_channel = channel();
    } else if (a == "--depth-channel") {
      o.depth_channel = channel();
    } else if (a == "--diff") {
      o.diff = arg.value();
    } else if (a == "--diff-png") {
      o.diff_png = arg.value();
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--sky-depth") {
      const double d = realOption(a, arg.value());
      if (!(d > 0.0)) throw UsageError("--sky-depth must be > 0");
      o.options.sky_depth = static_cast<float>(d);
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (" + kCompareSynopsis + ")");
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 2)
    throw UsageError("compare needs two EXRs, the candidate and the reference (" +
                     std::string(kCompareSynopsis) + ")");
  o.candidate = positional[0];
  o.reference = positional[1];
  return o;
}

void checkOutputs(const CompareArgs& o) {
  const std::vector<const std::string*> outputs = {&o.diff, &o.diff_png};
  for (const std::string* out : outputs) {
    if (out->empty()) continue;
    checkDestination(*out);
    for (const std::string* in : {&o.candidate, &o.reference})
      if (samePath(*out, *in)) throw Error("refusing to write over the input '" + *in + "'");
  }
  if (!o.diff.empty() && !o.diff_png.empty() && samePath(o.diff, o.diff_png) &&
      !isDeviceOrFifo(o.diff))
    throw Error("--diff and --diff-png name the same file '" + o.diff + "'");
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

template <typename Names>
std::string joined(const Names& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s.empty() ? "none" : s;
}

// Where the depth for the masks comes from.
struct DepthSource {
  std::string channel;
  bool from_reference = true;
};

DepthSource findDepth(const CompareArgs& o, const std::vector<std::string>& ref_names,
                      const std::vector<std::string>& cand_names) {
  if (!o.depth_channel.empty()) {
    if (has(ref_names, o.depth_channel)) return {o.depth_channel, true};
    if (has(cand_names, o.depth_channel)) return {o.depth_channel, false};
    throw Error("depth channel '" + o.depth_channel + "' is in neither '" + o.reference +
                "' nor '" + o.candidate + "'");
  }
  for (const char* name : kDepthChannels)
    if (has(ref_names, name)) return {name, true};
  for (const char* name : kDepthChannels)
    if (has(cand_names, name)) return {name, false};
  throw Error("no depth channel (" + joined(kDepthChannels) + ") in '" + o.reference + "' or '" +
              o.candidate + "': name one with --depth-channel");
}

// The channels to read from one file, without repeats.
std::vector<std::string> channelsToRead(const std::string& ao, const std::string& depth) {
  if (depth.empty() || depth == ao) return {ao};
  return {ao, depth};
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string number(const std::optional<double>& v, const char* format) {
  if (!v) return "n/a";
  if (std::isinf(*v)) return *v > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, *v);
  return buffer;
}

std::string row(const std::string& label, const std::string& interior,
                const std::string& silhouette) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%-28s %14s %14s\n", label.c_str(), interior.c_str(),
                silhouette.c_str());
  return buffer;
}

std::string table(const CompareArgs& o, const std::string& ref_channel, const DepthSource& depth,
                  const Comparison& c) {
  const AOMetrics& in = c.interior;
  const AOMetrics& sil = c.silhouette;
  auto count = [](size_t n) { return std::to_string(n); };
  char occluded[64], open[64];
  std::snprintf(occluded, sizeof occluded, "(ref < %g)", o.options.occluded_below);
  std::snprintf(open, sizeof open, "(ref > %g)", o.options.open_above);
  std::string s;
  s += "candidate  " + o.candidate + " [" + o.cand_channel + "]\n";
  s += "reference  " + o.reference + " [" + ref_channel + "]\n";
  s += "depth      " + (depth.from_reference ? o.reference : o.candidate) + " [" + depth.channel +
       "]\n";
  s += "size       " + sizeText(c.width, c.height) + ": " + count(c.geometry_pixels) +
       " geometry, " + count(c.sky_pixels) + " sky pixels\n\n";
  s += row("", "interior", "silhouette");
  s += row("pixels", count(in.pixels), count(sil.pixels));
  s += row("rmse", number(in.rmse, "%.6f"), number(sil.rmse, "%.6f"));
  s += row("mae", number(in.mae, "%.6f"), number(sil.mae, "%.6f"));
  s += row("bias (cand - ref)", number(in.bias, "%+.6f"), number(sil.bias, "%+.6f"));
  s += row(std::string("mae_occluded ") + occluded, number(in.mae_occluded, "%.6f"),
           number(sil.mae_occluded, "%.6f"));
  s += row(std::string("mae_open ") + open, number(in.mae_open, "%.6f"),
           number(sil.mae_open, "%.6f"));
  s += row("psnr (dB)", number(in.psnr, "%.2f"), number(sil.psnr, "%.2f"));
  s += row("ssim", number(in.ssim, "%.6f"), number(sil.ssim, "%.6f"));
  s += row(std::string("pixels_occluded ") + occluded, count(in.pixels_occluded),
           count(sil.pixels_occluded));
  s += row(std::string("pixels_open ") + open, count(in.pixels_open), count(sil.pixels_open));
  s += "\ncandidate values: " + count(c.nonfinite) + " non-finite, " + count(c.out_of_range) +
       " outside [0, 1]\n";
  s += "reference values: " + count(c.reference_nonfinite) + " non-finite, " +
       count(c.reference_out_of_range) + " outside [0, 1]\n";
  return s;
}

std::string json(const CompareArgs& o, const std::string& ref_channel, const DepthSource& depth,
                 const Comparison& c) {
  nlohmann::json j = nlohmann::json::parse(comparisonJson(c));
  j["candidate"] = {{"path", o.candidate}, {"channel", o.cand_channel}};
  j["reference"] = {{"path", o.reference}, {"channel", ref_channel}};
  j["depth_channel"] = depth.channel;
  j["depth_file"] = depth.from_reference ? "reference" : "candidate";
  j["sky_depth"] = o.options.sky_depth;
  return j.dump(2) + "\n";
}

}  // namespace

int compareCommand(const Args& args) {
  const CompareArgs o = parseCompareArgs(args);
  if (o.help) {
    std::cout << kCompareUsage;
    return 0;
  }
  checkOutputs(o);

  const std::vector<std::string> cand_names = exrChannelNames(o.candidate);
  const std::vector<std::string> ref_names = exrChannelNames(o.reference);
  if (!has(cand_names, o.cand_channel))
    throw Error("candidate '" + o.candidate + "' has no channel '" + o.cand_channel +
                "' (it has: " + joined(cand_names) + "; name one with --cand-channel)");
  std::string ref_channel = o.ref_channel;
  if (ref_channel.empty()) {
    for (const char* name : kReferenceChannels)
      if (ref_channel.empty() && has(ref_names, name)) ref_channel = name;
    if (ref_channel.empty())
      throw Error("reference '" + o.reference + "' has no channel " + joined(kReferenceChannels) +
                  " (it has: " + joined(ref_names) + "; name one with --ref-channel)");
  } else if (!has(ref_names, ref_channel)) {
    throw Error("reference '" + o.reference + "' has no channel '" + ref_channel +
                "' (it has: " + joined(ref_names) + ")");
  }
  const DepthSource depth = findDepth(o, ref_names, cand_names);

  const ExrChannels cand = readExrChannels(
      o.candidate, channelsToRead(o.cand_channel, depth.from_reference ? "" : depth.channel));
  const ExrChannels ref = readExrChannels(
      o.reference, channelsToRead(ref_channel, depth.from_reference ? depth.channel : ""));
  if (cand.width != ref.width || cand.height != ref.height)
    throw Error("candidate '" + o.candidate + "' is " + sizeText(cand.width, cand.height) +
                " but reference '" + o.reference + "' is " + sizeText(ref.width, ref.height));
  const std::vector<float>& depth_values =
      depth.from_reference ? ref[depth.channel] : cand[depth.channel];

  const int w = cand.width;
  const int h = cand.height;
  const Comparison comparison =
      compareAO(w, h, cand[o.cand_channel], ref[ref_channel], depth_values, o.options);

  if (!o.diff.empty() || !o.diff_png.empty()) {
    const std::vector<float> difference =
        aoDifference(w, h, cand[o.cand_channel], ref[ref_channel], depth_values, o.options);
    StagedOutputs outputs;
    if (!o.diff.empty())
      outputs.write(o.diff, [&](const std::string& path) {
        writeSingleChannelExr(path, w, h, difference, "Y");
      });
    if (!o.diff_png.empty())
      outputs.write(o.diff_png, [&](const std::string& path) {
        writeRgbPng(path, w, h, diffColours(w, h, difference, depth_values, o.options));
      });
    outputs.commit();
  }

  std::cout << (o.json ? json(o, ref_channel, depth, comparison)
                       : table(o, ref_channel, depth, comparison));
  return 0;
}

}  // namespace ssao::cli
