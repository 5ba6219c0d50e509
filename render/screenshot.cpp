#include <stb/stb_image_write.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "render/gl.h"
#include "render/mesh_renderer.h"

namespace meshsmooth::render {

bool save_framebuffer_png(int width, int height, const std::string& path, std::string* error) {
  std::vector<unsigned char> pixels(size_t(width) * size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one; PNG's is the top.
  const size_t stride = size_t(width) * 3;
  std::vector<unsigned char> flipped(pixels.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(flipped.data() + size_t(y) * stride,
                pixels.data() + size_t(height - 1 - y) * stride, stride);
  errno = 0;
  if (!stbi_write_png(path.c_str(), width, height, 3, flipped.data(), int(stride))) {
    if (error)
      *error = path + ": cannot write PNG" + (errno ? ": " + std::string(strerror(errno)) : "");
    return false;
  }
  return true;
}

}  // namespace meshsmooth::render
