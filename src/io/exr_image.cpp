#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include "cs/io/atomic_write.h"
#include "cs/io/image_writers.h"
#include "cs/io/io_error.h"

namespace cs::io {

void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& names, const std::vector<float>& data) {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    try {
      Imf::Header header(width, height);
      for (const auto& n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
      Imf::FrameBuffer fb;
      const std::size_t stride = names.size() * sizeof(float);
      for (std::size_t c = 0; c < names.size(); ++c) {
        // const_cast: Imf::Slice takes char*, but an output file only reads it.
        char* base = reinterpret_cast<char*>(const_cast<float*>(data.data() + c));
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, base, stride, stride * width));
      }
      Imf::OutputFile out(tmp.c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(height);
    } catch (const std::exception& e) {
      throw IoError(file, std::string("cannot write EXR: ") + e.what());
    }
  });
}

}  // namespace cs::io
