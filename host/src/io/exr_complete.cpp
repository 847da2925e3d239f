// Whether an output of an earlier run is whole (--skip-existing).
#include <OpenEXR/ImfInputFile.h>

#include <exception>
#include <string>
#include <vector>

#include "io/exr_internal.hpp"

namespace ssao {

using namespace exr;

bool isCompleteExr(const std::string& path, ImageSize expected) {
  try {
    checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const ImageSize size = dataWindowSize(path, window);
    if (size.width != expected.width || size.height != expected.height || !file.isComplete())
      return false;
    // The last chunk is the last one written: read its first channel's bottom row.
    const Imf::ChannelList& channels = file.header().channels();
    if (channels.begin() == channels.end()) return false;
    std::vector<float> row(size_t(size.width));
    Imf::FrameBuffer frame;
    const Imath::Box2i bottom(Imath::V2i(window.min.x, window.max.y), window.max);
    addSlice(frame, channels.begin().name(), row.data(), bottom, sizeof(float));
    file.setFrameBuffer(frame);
    file.readPixels(window.max.y, window.max.y);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace ssao
