// PNG through libpng: the hot path of every figure, with no OpenImageIO.
#include "image.h"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace ll {

// How a figure is compressed, chosen by measurement: bench-png-settings
// (bench/png_settings.cpp; ci/bench runs it) encodes the nine lecture
// figures at 900x900 (7.3 Mpixels) for each zlib level and row filter.
// Medians on this project's 2-core machine, ms for all nine / bytes:
//   level 6, adaptive filter (libpng's default, and OpenImageIO's): 226 ms, 318 KB
//   level 9, adaptive: 927 ms, 275 KB        level 1, no filter:  48 ms, 710 KB
//   level 1, UP:        54 ms, 525 KB        level 3, SUB:        63 ms, 468 KB
//   level 3, UP:        64 ms, 462 KB        level 3, adaptive:  137 ms, 471 KB
// One 3840x2160 figure: level 3 UP 57 ms, 343 KB; level 6 adaptive 182 ms, 172 KB.
// A lecture figure is a smooth gradient on a flat background. The UP filter
// turns the background into zero rows and gradients into small numbers;
// libpng's adaptive choice costs twice the time for no smaller file, and
// zlib's levels above 3 trade three times the time for a third of the size.
// Level 3 with UP: 7 ms a figure instead of 25, files 1.5x libpng's default
// (2x at 4K). A figure costs its pixels, not its compression.
const PngSettings kPngSettings = {3, PNG_FILTER_UP, Z_DEFAULT_STRATEGY};

std::string image_extension(const std::string &path) {
    const size_t slash = path.rfind('/');
    const size_t dot = path.rfind('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot + 1);
    for (char &c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

namespace {

// libpng reports errors through a callback that must not return: it keeps
// the message and jumps back to the setjmp in the caller.
struct PngIo {
    std::string error;
    std::vector<unsigned char> bytes;  // writing: the encoded file
    FILE *in = nullptr;                // reading
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto *io = static_cast<PngIo *>(png_get_error_ptr(png));
    try {
        if (io->error.empty()) io->error = message;
    } catch (const std::bad_alloc &) {
    }
    png_longjmp(png, 1);
}

// Warnings (an unknown chunk, a bad CRC in an ancillary chunk) change no
// pixel; libpng would print them, and a lightlab error is one line.
void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t length) {
    auto *io = static_cast<PngIo *>(png_get_io_ptr(png));
    // No C++ exception may cross libpng's C frames, and no longjmp may leave
    // a catch block: note the failure, then jump.
    bool stored = true;
    try {
        io->bytes.insert(io->bytes.end(), data, data + length);
    } catch (const std::bad_alloc &) {
        stored = false;
    }
    if (!stored) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

void on_read(png_structp png, png_bytep data, png_size_t length) {
    auto *io = static_cast<PngIo *>(png_get_io_ptr(png));
    if (std::fread(data, 1, length, io->in) != length)
        png_error(png, std::ferror(io->in) ? std::strerror(errno) : "the file ends early (truncated?)");
}

}  // namespace

bool is_png_path(const std::string &path) { return image_extension(path) == "png"; }

std::string write_all(int fd, const unsigned char *data, size_t size) {
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, data + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return n < 0 ? std::strerror(errno) : "the disk took no more bytes";
        done += static_cast<size_t>(n);
    }
    return "";
}

std::string write_png(const Image &image, int fd, const PngSettings &settings) {
    std::vector<unsigned char> bytes;
    const std::string why = encode_png(image, &bytes, settings);
    return why.empty() ? write_all(fd, bytes.data(), bytes.size()) : why;
}

std::string encode_png(const Image &image, std::vector<unsigned char> *bytes, const PngSettings &settings) {
    PngIo io;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
    if (!png) return "out of memory";
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return "out of memory";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return io.error.empty() ? "libpng failed" : io.error;
    }
    png_set_write_fn(png, &io, on_write, on_flush);
    // Nothing but the pixels: no time (tIME), text or offsets, so the same
    // image always gives the same bytes.
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, settings.level);
    png_set_compression_strategy(png, settings.strategy);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, settings.filters);
    // IDAT chunks of 256 KiB rather than libpng's 8 KiB: fewer chunk headers.
    png_set_compression_buffer_size(png, 256 * 1024);
    png_write_info(png, info);
    const size_t row = static_cast<size_t>(image.width) * 3;
    for (int y = 0; y < image.height; y++)
        png_write_row(png, const_cast<png_bytep>(&image.rgb[static_cast<size_t>(y) * row]));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    *bytes = std::move(io.bytes);
    return "";
}

std::string read_png(const std::string &path, Image *out) {
    PngIo io;
    io.in = std::fopen(path.c_str(), "rb");
    if (!io.in) return std::strerror(errno);
    unsigned char signature[8] = {};
    if (std::fread(signature, 1, 8, io.in) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
        std::fclose(io.in);
        return "not a PNG file (it does not start with PNG's signature)";
    }
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        std::fclose(io.in);
        return "out of memory";
    }
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        std::fclose(io.in);
        return io.error.empty() ? "libpng failed" : io.error;
    }
    png_set_read_fn(png, &io, on_read);
    png_set_sig_bytes(png, 8);
    // Nothing larger than lightlab renders: a 60-byte file may claim
    // 30000x30000 pixels, and its rows would be allocated before the data
    // is found missing.
    png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
    png_read_info(png, info);
    const int type = png_get_color_type(png, info);
    if (!(type & PNG_COLOR_MASK_COLOR)) {
        // Kept before the jump: longjmp must not leave a C++ temporary behind.
        io.error = std::string("has ") + ((type & PNG_COLOR_MASK_ALPHA) ? "2" : "1") +
                   " channel(s); lightlab compares RGB images";
        png_error(png, "grey image");
    }
    // Palettes and low bit depths to 8-bit RGB, 16 bits rounded to 8, and
    // alpha dropped (the colour as stored, not multiplied by alpha).
    png_set_expand(png);
    png_set_scale_16(png);
    png_set_strip_alpha(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != static_cast<size_t>(w) * 3) png_error(png, "unexpected pixel layout");
    out->width = static_cast<int>(w);
    out->height = static_cast<int>(h);
    bool allocated = true;
    try {
        out->rgb.assign(static_cast<size_t>(w) * h * 3, 0);
    } catch (const std::bad_alloc &) {
        allocated = false;
    }
    if (!allocated) png_error(png, "too large for this machine's memory");
    rows.resize(h);
    for (png_uint_32 y = 0; y < h; y++) rows[y] = &out->rgb[static_cast<size_t>(y) * w * 3];
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(io.in);
    return "";
}

}  // namespace ll
