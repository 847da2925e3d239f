#pragma once
// Reading a frame's G-buffer from a file of any type the library reads (today: OpenEXR).
#include <string>

#include "ssao/export.hpp"
#include "ssao/gbuffer.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// Reads the G-buffer of `path` with the reader of its type: the type its first bytes say, or,
// where they cannot be read first (a missing file, a FIFO), the one its extension names, else
// OpenEXR's (whose reader then says why it cannot open the file). A readable file of no known
// type throws ssao::Error "cannot read 'PATH': not an OpenEXR file". See readGBuffer.
GBuffer readFrame(const std::string& path, const ChannelRequest& request);

// `path` without the extension of a frame file type (".exr", any case), else `path` itself:
// what the files beside the input are named after (STEM.json).
std::string frameStem(const std::string& path);

}  // namespace ssao
SSAO_PUBLIC_END
