// Images: the framebuffer read back, written to files and read from them.
//
// PNG, the default and what every figure uses, goes through libpng in the
// runtime itself. Every other format, and the comparison metrics, go through
// OpenImageIO, which lives in a plugin (liblightlab-oiio.so, oiio_plugin.cpp)
// opened with dlopen only when such a path is taken: linking OpenImageIO
// costs a process ~0.45 s of dynamic loading (Debian's brings 263 shared
// libraries: OpenCV, ffmpeg, libheif...), a hundred times a frame.
#pragma once

#include <string>
#include <vector>

namespace ll {

// 8-bit RGB, top row first.
struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

// Writes `frames` (all of one size) as one animation at `fps` frames a
// second to `path`, whose format must hold several images (.gif), as
// write_image writes: a temporary name, then renamed. Throws Error.
void write_animation(const std::vector<Image> &frames, const std::string &path, double fps,
                     const std::string &option = "--output");

// Reads the current read buffer (w x h at the origin) as an Image, turning
// GL's bottom-up rows into top-row-first.
Image read_framebuffer(int width, int height);

// Writes `image` to `path` in the format its extension names (.png through
// libpng; anything else through OpenImageIO), to a temporary name beside it
// first and then renamed, so a failure never leaves a partial or stale file.
// The same image always gives the same bytes (see image.cpp). Throws Error,
// its sentence starting with "<option> <path>".
void write_image(const Image &image, const std::string &path, const std::string &option = "--output");

// The file an output path names: `path` itself, or, when it is a symbolic
// link, the file the link leads to (written through, the link kept).
std::string resolve_output_path(const std::string &path);

// Reads an image as 8-bit RGB (PNG through libpng, anything else through
// OpenImageIO). Alpha, where the file has it, is dropped, not multiplied in.
// Throws Error(kUsageError) with a sentence when it can't.
Image read_image(const std::string &path);

// --supersample N: each n x n block of `image` averaged into one pixel (a
// box filter, the exact area average, rounded to nearest); the size must
// divide by n.
Image box_downsample(const Image &image, int n);

// Throws Error(kUsageError) unless `path` ends in an extension lightlab can
// write; the sentence starts with "<option> <path>" and lists the extensions
// that work. PNG is answered without loading OpenImageIO.
void check_image_extension(const std::string &path, const std::string &option);

// The extensions lightlab writes, ".png" first, then OpenImageIO's (loads it).
std::vector<std::string> writable_extensions();

// ---- PNG through libpng (png.cpp) -------------------------------------------
// The extension of the path's last component, lower case, without the dot
// ("" when there is none).
std::string image_extension(const std::string &path);
// True when the path's extension is .png (any case).
bool is_png_path(const std::string &path);

// zlib level and row filter for write_png; kPngSettings (png.cpp) says
// which lightlab uses, and why.
struct PngSettings {
    int level;    // zlib compression level, 0-9
    int filters;  // libpng PNG_FILTER_* mask: one filter, or several for libpng's per-row choice
    int strategy; // zlib strategy (Z_DEFAULT_STRATEGY, Z_FILTERED, Z_RLE...)
};
extern const PngSettings kPngSettings;

// The largest width or height lightlab renders or reads (osmesa's limit).
constexpr unsigned kMaxImageSide = 16384;

// Encodes `image` as PNG into `bytes`. Returns "" on success, else why
// it failed (libpng's message).
std::string encode_png(const Image &image, std::vector<unsigned char> *bytes,
                       const PngSettings &settings = kPngSettings);
// encode_png, then every byte into `fd`. Returns "" on success, else why.
std::string write_png(const Image &image, int fd, const PngSettings &settings = kPngSettings);
// Writes all of `data` to `fd`, through EINTR and short writes. Returns ""
// on success, else why (a full disk: "No space left on device").
std::string write_all(int fd, const unsigned char *data, size_t size);

// Decodes the PNG at `path` into 8-bit RGB. Returns "" on success, else why.
std::string read_png(const std::string &path, Image *out);


// Checks that `path` can be written as an image: a known extension and a
// directory that exists and is writable. Throws Error otherwise, its
// sentence starting with "<option> <path>".
void check_output_path(const std::string &path, const std::string &option = "--output");

}  // namespace ll
