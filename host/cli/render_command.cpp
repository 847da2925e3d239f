// `ssao render IN.exr -o OUT.exr ...`: a G-buffer EXR in, an AO EXR (+ PNG, + report) out; or
// a sequence of them (frame patterns with --frames, or a list of inputs) in one run.
#include <filesystem>
#include <future>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include "commands.hpp"
#include "frame_renderer.hpp"
#include "frame_sequence.hpp"
#include "options.hpp"
#include "output_files.hpp"
#include "report.hpp"
#include "sequence_progress.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"
#include "ssao/png_io.hpp"

namespace ssao::cli {
namespace {

RenderOptions forFrame(const RenderOptions& o, const FrameFiles& f) {
  RenderOptions frame = o;
  frame.input = f.input;
  frame.output = f.output;
  frame.png = f.png;
  frame.report = f.report;
  return frame;
}

std::string canonical(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::weakly_canonical(path, ignored).string();
}

// No frame's output is another frame's input or camera file (each frame checks its own).
void checkAcrossFrames(const RenderOptions& o, const std::vector<FrameFiles>& frames) {
  std::set<std::string> inputs;
  for (const FrameFiles& f : frames) {
    inputs.insert(canonical(f.input));
    if (const std::string camera = cameraFileFor(o.camera, f.input); !camera.empty())
      inputs.insert(canonical(camera));
  }
  for (const FrameFiles& f : frames)
    for (const std::string* out : {&f.output, &f.png, &f.report})
      if (!out->empty() && inputs.count(canonical(*out)))
        throw Error("refusing to write over an input of the sequence: '" + *out + "'");
}

// What --skip-existing finds of a frame's outputs: none of them, all of them complete (a whole
// file of the input's size, a report that parses), or some missing or broken (the frame is
// rendered again).
enum class Existing { None, Complete, Incomplete };

Existing existingOutputs(const FrameFiles& f) {
  std::error_code ignored;
  bool any = false, all = true;
  for (const std::string* out : {&f.output, &f.png, &f.report}) {
    if (out->empty()) continue;
    if (std::filesystem::exists(*out, ignored))
      any = true;
    else
      all = false;
  }
  if (!any) return Existing::None;
  if (!all) return Existing::Incomplete;
  ImageSize size;
  try {
    size = exrImageSize(f.input);
  } catch (const Error&) {
    return Existing::Incomplete;  // the render says what is wrong with the input
  }
  const bool complete = isCompleteExr(f.output, size) &&
                        (f.png.empty() || isCompletePng(f.png, size.width, size.height)) &&
                        (f.report.empty() || isCompleteReport(f.report, size));
  return complete ? Existing::Complete : Existing::Incomplete;
}

// The frames one after another on one renderer, in three stages that overlap: the next frame's
// G-buffer is read and the last one's outputs are written on other threads while the device
// works on the current one. Messages still come in frame order.
int renderSequence(const RenderOptions& o, const std::vector<FrameFiles>& frames,
                   WallTimes opening) {
  checkAcrossFrames(o, frames);
  FrameRenderer renderer(o);
  opening.mark("device_open");
  SequenceProgress progress(static_cast<int>(frames.size()));

  std::vector<size_t> to_render;
  std::vector<Existing> existing(frames.size(), Existing::None);
  for (size_t i = 0; i < frames.size(); ++i) {
    if (o.skip_existing) existing[i] = existingOutputs(frames[i]);
    if (existing[i] != Existing::Complete) to_render.push_back(i);
  }
  const auto loadAhead = [&](size_t i, WallTimes wall) {
    return std::async(std::launch::async, FrameRenderer::load, forFrame(o, frames[i]), wall);
  };
  std::future<LoadedFrame> next;
  if (!to_render.empty()) next = loadAhead(to_render[0], opening);

  struct Writing {
    std::future<FrameResult> result;
    long frame;
    std::string output;
  };
  std::optional<Writing> writing;
  // Waits for the frame being written and reports it; false when it failed and the run stops.
  const auto finishWriting = [&]() {
    if (!writing) return true;
    Writing w = std::move(*writing);
    writing.reset();
    try {
      const FrameResult r = w.result.get();
      progress.rendered(w.frame, w.output, r.wall.total(), r.device_ms);
      return true;
    } catch (const std::exception& e) {
      progress.failed(w.frame, oneLine(e.what()));
      return o.keep_going;
    }
  };

  size_t rendered = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameFiles& f = frames[i];
    const long number = f.frame.value_or(0);
    if (existing[i] == Existing::Complete) {
      if (!finishWriting()) return progress.finish(true), 1;
      progress.skipped(number, f.output);
      continue;
    }
    if (existing[i] == Existing::Incomplete) progress.incomplete(number, f.output);
    try {
      std::future<LoadedFrame> current = std::move(next);
      if (++rendered < to_render.size()) next = loadAhead(to_render[rendered], {});
      RenderedFrame frame = renderer.compute(current.get());
      if (!finishWriting()) return progress.finish(true), 1;
      writing = Writing{
          std::async(std::launch::async,
                     [frame = std::move(frame)]() mutable { return FrameRenderer::write(frame); }),
          number, f.output};
    } catch (const std::exception& e) {
      const bool go_on = finishWriting();
      progress.failed(number, oneLine(e.what()));
      if (!go_on || !o.keep_going) return progress.finish(i + 1 < frames.size()), 1;
    }
  }
  finishWriting();
  progress.finish(false);
  return progress.totals().failed > 0 ? 1 : 0;
}

}  // namespace

int renderCommand(const Args& args) {
  WallTimes start;
  // Coarse (the kernel's clock ticks, 10 ms here) but the only view of the dynamic loading.
  start.add("process_start", msSinceProcessStart());
  const RenderOptions o = parseRenderOptions(args);
  if (o.help) {
    std::cout << kRenderUsage;
    return 0;
  }
  // OpenEXR decompresses and compresses chunks on its own threads.
  setExrThreadCount(static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<FrameFiles> frames =
      expandFrames({o.inputs, o.output, o.png, o.report, o.frames});
  start.mark("options");
  if (frames.size() > 1 || frames.front().frame) return renderSequence(o, frames, start);

  if (o.skip_existing) {
    const Existing existing = existingOutputs(frames.front());
    if (existing == Existing::Complete) {
      std::cerr << "ssao: skipped: '" << o.output << "' exists\n";
      return 0;
    }
    if (existing == Existing::Incomplete)
      std::cerr << "ssao: '" << o.output
                << "' (or another output) is incomplete: rendering it "
                   "again\n";
  }
  FrameRenderer renderer(o);
  start.mark("device_open");
  RenderedFrame frame = renderer.compute(FrameRenderer::load(forFrame(o, frames.front()), start));
  FrameRenderer::write(frame);
  return 0;
}

}  // namespace ssao::cli
