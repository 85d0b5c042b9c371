// Reading the framebuffer and writing it through OpenImageIO.
#include "runtime.h"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace ll {

Image read_framebuffer(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    const size_t row = static_cast<size_t>(width) * 3;
    std::vector<unsigned char> bottom_up(row * static_cast<size_t>(height));
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    img.rgb.resize(bottom_up.size());
    for (int y = 0; y < height; y++)
        std::memcpy(&img.rgb[static_cast<size_t>(y) * row],
                    &bottom_up[static_cast<size_t>(height - 1 - y) * row], row);
    return img;
}

void write_image(const Image &image, const std::string &path) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw Error(kUsageError, "--output " + path + ": unknown image extension (use .png, .tif, .exr or .jpg)");
    // A temporary name in the same directory (so rename is atomic), keeping
    // the extension last for tools that look at it.
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::string tmp = dir + "." + base + ".tmp" + std::to_string(getpid());

    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
    bool ok = out->open(tmp, spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, image.rgb.data()) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, "--output " + path + ": cannot write the image (" +
                                         (why.empty() ? std::strerror(errno) : why) + ")");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, "--output " + path + ": cannot rename the finished image into place (" + why + ")");
    }
}

}  // namespace ll
