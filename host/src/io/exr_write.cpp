// Writing: new EXRs of FLOAT channels, via temporary files renamed into place.
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "io/exr_internal.hpp"
#include "io/temporary_file.hpp"

namespace ssao {
namespace exr {
namespace {

// OpenEXR's writer on the descriptor of a TemporaryFile, so that it never opens a path itself.
// A failed write is also remembered: OpenEXR writes the offset table from its destructor,
// which swallows the exception.
class DescriptorStream : public Imf::OStream {
 public:
  DescriptorStream(int fd, const std::string& name) : Imf::OStream(name.c_str()), fd_(fd) {}

  void write(const char c[], int n) override {
    try {
      writeAll(fd_, c, static_cast<size_t>(n));
    } catch (const Error& e) {
      failure_ = e.what();
      throw;
    }
    position_ += static_cast<uint64_t>(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override {
    if (::lseek(fd_, static_cast<off_t>(position), SEEK_SET) < 0) fail();
    position_ = position;
  }
  const std::string& failure() const { return failure_; }

 private:
  [[noreturn]] void fail() {
    failure_ = std::strerror(errno);
    throw Error(failure_);
  }
  int fd_;
  uint64_t position_ = 0;
  std::string failure_;
};

}  // namespace

void writeViaTemporary(const std::string& path, const std::function<void(Imf::OStream&)>& write) {
  try {
    TemporaryFile file(path);
    DescriptorStream stream(file.fd(), path);
    write(stream);
    if (!stream.failure().empty()) throw Error(stream.failure());
    file.commit();
  } catch (const std::exception& e) {
    throw Error("cannot write EXR '" + path + "': " + oneLine(e.what()));
  }
}

}  // namespace exr

namespace {

void writeFile(Imf::OStream& stream, const ExrChannels& image, const std::string& note) {
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const std::string& name : image.names)
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  if (!note.empty()) header.insert("Note", Imf::StringAttribute(note));

  Imf::FrameBuffer frame;
  for (size_t c = 0; c < image.names.size(); ++c) {
    // OpenEXR's Slice takes a non-const pointer for both directions; an output file only reads.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.values[c].data()));
    frame.insert(image.names[c],
                 Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * image.width));
  }
  Imf::OutputFile out(stream, header);
  out.setFrameBuffer(frame);
  out.writePixels(image.height);
}

}  // namespace

void writeExr(const std::string& path, const ExrChannels& image, const std::string& note) {
  const std::string prefix = "cannot write EXR '" + path + "': ";
  if (image.width <= 0 || image.height <= 0) throw Error(prefix + "image size must be positive");
  if (image.names.empty() || image.names.size() != image.values.size())
    throw Error(prefix + "needs one value array per channel name");
  for (size_t c = 0; c < image.names.size(); ++c) {
    if (image.names[c].empty()) throw Error(prefix + "channel name is empty");
    if (image.values[c].size() != size_t(image.width) * size_t(image.height)) {
      throw Error(prefix + std::to_string(image.values[c].size()) + " values for a " +
                  std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    }
  }
  exr::writeViaTemporary(path, [&](Imf::OStream& stream) { writeFile(stream, image, note); });
}

void writeSingleChannelExr(const std::string& path, int width, int height,
                           const std::vector<float>& values, const std::string& channel,
                           const std::string& note) {
  ExrChannels image;
  image.width = width;
  image.height = height;
  image.names = {channel};
  image.values = {values};
  writeExr(path, image, note);
}

}  // namespace ssao
