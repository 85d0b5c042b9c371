// liblightlab-oiio.so: every image format but PNG, and the comparison
// metrics, through OpenImageIO. The runtime opens this plugin only when it
// needs it (image.h says why); oiio_plugin.h is the whole interface.
#include "oiio_plugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <sys/stat.h>

namespace {

// One line: OpenImageIO joins the messages it queued with newlines.
void set_why(char *why, size_t size, const std::string &text) {
    if (!why || size == 0) return;
    std::string line;
    for (char c : text) {
        if (c != '\n' && c != '\r') line += c;
        else if (!line.empty() && line.back() != ' ') line += "; ";
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == ';')) line.pop_back();
    std::snprintf(why, size, "%s", line.c_str());
}

// What a file holds, said truthfully. lightlab's images are the
// framebuffer's 8-bit values, which a display shows as sRGB (GL writes
// them unchanged, and viewers take an untagged PNG as sRGB). Formats that
// hold floats in linear light by convention (OpenEXR, Radiance HDR) get
// the values decoded to linear light with the sRGB curve (IEC 61966-2-1)
// and say "Linear"; every other format keeps the 8-bit values and says
// "sRGB" in its description. Reading does the inverse, so an EXR lightlab
// wrote reads back as the very 8-bit values (half floats keep 11 bits, and
// the sRGB curve's smallest step between two codes, at 254 to 255, is 0.9%
// in linear light: far more than half's rounding, 0.05%).
double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double v) {
    v = std::min(std::max(v, 0.0), 1.0);
    return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}
bool linear_format(const std::string &format) { return format == "openexr" || format == "hdr"; }

struct Truthful {
    OIIO::ImageSpec spec;
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    const void *data = nullptr;
    std::vector<float> linear;
};

Truthful truthful(const std::string &format, int w, int h, const unsigned char *rgb, const char *datetime) {
    Truthful t;
    t.spec = OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8);
    // TIFF and OpenEXR store a date; without one OpenImageIO takes the
    // clock's, and two runs differ.
    if (datetime) t.spec.attribute("DateTime", datetime);
    if (linear_format(format)) {
        t.spec.set_format(format == "openexr" ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
        t.spec.attribute("oiio:ColorSpace", "Linear");
        t.spec.attribute("ImageDescription",
                         "lightlab: an 8-bit framebuffer (sRGB as displayed), decoded to linear light with the "
                         "sRGB curve");
        t.linear.resize(static_cast<size_t>(w) * h * 3);
        for (size_t i = 0; i < t.linear.size(); i++) t.linear[i] = static_cast<float>(srgb_to_linear(rgb[i] / 255.0));
        t.type = OIIO::TypeDesc::FLOAT;
        t.data = t.linear.data();
    } else {
        // (Not oiio:ColorSpace "sRGB": OpenImageIO 2.4's TIFF writer then
        // writes an EXIF block through the in-memory proxy that leaves the
        // file without its ImageLength tag, unreadable.)
        t.spec.attribute("ImageDescription", "lightlab: an 8-bit framebuffer, sRGB as displayed");
        t.data = rgb;
    }
    return t;
}

// OpenImageIO's writers that cannot give a lightlab image back as a file,
// or not the same file twice. Measured with OpenImageIO 2.4 (Debian 12).
bool excluded(const std::string &format, const std::string &ext) {
    static const std::set<std::string> formats = {
        "null",   // discards the image
        "term",   // draws the image on the terminal; writes no file
        "zfile",  // depth maps: one channel only
        "ico",    // at most 256x256 pixels
        "sgi",    // 2.4 leaves uninitialised bytes in the header: two runs differ
        "rla",    // stores the time of writing from the clock, ignoring DateTime
        "dpx",    // stores the name it was written under, a temporary one: two runs differ
    };
    // .pgm and .pbm are grey and bitmap formats; OpenImageIO writes a colour
    // (P6) file under those names. .ppm and .pnm are kept.
    return formats.count(format) || ext == "pgm" || ext == "pbm";
}

const std::string &writable_list() {
    static const std::string list = [] {
        std::set<std::string> writers;
        std::stringstream outputs(OIIO::get_string_attribute("output_format_list"));
        for (std::string f; std::getline(outputs, f, ',');) writers.insert(f);
        // "format:ext,ext;format:ext..."
        std::set<std::string> exts;
        std::stringstream formats(OIIO::get_string_attribute("extension_list"));
        for (std::string entry; std::getline(formats, entry, ';');) {
            const size_t colon = entry.find(':');
            if (colon == std::string::npos) continue;
            const std::string format = entry.substr(0, colon);
            if (!writers.count(format)) continue;
            std::stringstream e(entry.substr(colon + 1));
            for (std::string ext; std::getline(e, ext, ',');) {
                if (ext.empty() || excluded(format, ext)) continue;
                // Some extensions are read-only aliases (.dib, .j2c, .pfm):
                // keep those a writer answers to.
                if (auto out = OIIO::ImageOutput::create("x." + ext)) exts.insert(ext);
                else OIIO::geterror();
            }
        }
        std::string joined;
        for (const auto &e : exts) joined += (joined.empty() ? "" : " ") + e;
        return joined;
    }();
    return list;
}

const char *writable_extensions() { return writable_list().c_str(); }

int encode_rgb8(const char *format_path, int w, int h, const unsigned char *rgb, const char *datetime,
                unsigned char **bytes, size_t *size, char *why, size_t why_size) {
    try {
        auto out = OIIO::ImageOutput::create(format_path);
        if (!out) {
            set_why(why, why_size, "OpenImageIO has no writer for it (" + OIIO::geterror() + ")");
            return 0;
        }
        if (!out->supports("ioproxy")) return -1;
        // In memory: the runtime writes the bytes and checks every write,
        // which some of OpenImageIO's writers do not (BMP and Targa on a full
        // disk leave a short file and report success; libjpeg exits).
        //
        // The writer is given a name in no directory that exists: some
        // writers that say they take a proxy ignore it (OpenImageIO 2.5 to
        // 3.1's GIF writer reads the proxy from the previous open's spec;
        // 3.1's JPEG 2000 codestream and HTJ2K writers write nothing), and
        // such a writer must fail, never write the user's file itself. A
        // writer that fails or gives no bytes then takes the file route
        // (return -1: it writes lightlab's temporary file, read back).
        std::vector<unsigned char> buffer;
        OIIO::Filesystem::IOVecOutput memory(buffer);
        OIIO::Filesystem::IOProxy *proxy = &memory;
        Truthful t = truthful(out->format_name(), w, h, rgb, datetime);
        t.spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        const std::string nowhere = "/nonexistent-lightlab-in-memory/image" + OIIO::Filesystem::extension(format_path);
        const bool ok = out->open(nowhere, t.spec) && out->write_image(t.type, t.data) && out->close();
        if (!ok || buffer.empty()) {
            out->geterror();  // this route's message is not the user's: the file route says its own
            return -1;
        }
        *bytes = static_cast<unsigned char *>(std::malloc(buffer.size()));
        if (!*bytes) {
            set_why(why, why_size, "out of memory");
            return 0;
        }
        std::memcpy(*bytes, buffer.data(), buffer.size());
        *size = buffer.size();
        return 1;
    } catch (const std::exception &e) {
        set_why(why, why_size, e.what());
        return 0;
    }
}

int write_rgb8(const char *path, const char *format_path, int w, int h, const unsigned char *rgb,
               const char *datetime, char *why, size_t why_size) {
    try {
        auto out = OIIO::ImageOutput::create(format_path);
        if (!out) {
            set_why(why, why_size, "OpenImageIO has no writer for it (" + OIIO::geterror() + ")");
            return 0;
        }
        const Truthful t = truthful(out->format_name(), w, h, rgb, datetime);
        if (out->open(path, t.spec) && out->write_image(t.type, t.data) && out->close()) {
            // A writer that fails without saying so leaves an empty file.
            struct stat st {};
            if (stat(path, &st) == 0 && st.st_size > 0) return 1;
            set_why(why, why_size, "OpenImageIO's writer left an empty file");
            return 0;
        }
        std::string message = out->geterror();
        set_why(why, why_size, message.empty() ? std::string(std::strerror(errno)) : message);
        return 0;
    } catch (const std::exception &e) {
        set_why(why, why_size, e.what());
        return 0;
    }
}

// Sets every frame's delay in a GIF file, in hundredths of a second, where
// the file keeps it: the Graphic Control Extension before each image (GIF89a
// specification, section 23). OpenImageIO's GIF writer computes the delay
// from FramesPerSecond, but from 2.5 until the fix in 3.2 it reads the
// attribute from the spec of the previous open instead of the one given
// (gifoutput.cpp, GIFOutput::open), so every file got 100 (1 s a frame).
// Walking the blocks (never searching the bytes, which the LZW data could
// contain) makes the delay what was asked on every OpenImageIO.
bool set_gif_delays(const char *path, int hundredths, std::string *why) {
    FILE *f = std::fopen(path, "r+b");
    if (!f) {
        *why = std::strerror(errno);
        return false;
    }
    std::vector<unsigned char> b;
    unsigned char chunk[65536];
    for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) b.insert(b.end(), chunk, chunk + n);
    auto fail = [&](const std::string &what) {
        std::fclose(f);
        *why = what;
        return false;
    };
    if (b.size() < 13 || std::memcmp(b.data(), "GIF89a", 6) != 0) return fail("OpenImageIO wrote no GIF89a header");
    size_t at = 13;
    if (b[10] & 0x80) at += 3u << ((b[10] & 7) + 1);  // the global colour table
    auto skip_sub_blocks = [&]() {
        while (at < b.size() && b[at] != 0) at += 1 + b[at];
        at++;  // the terminator
    };
    int frames = 0;
    while (at < b.size() && b[at] != 0x3B) {  // 0x3B: the trailer
        if (b[at] == 0x21 && at + 1 < b.size()) {  // an extension
            if (b[at + 1] == 0xF9 && at + 7 < b.size() && b[at + 2] == 4) {
                b[at + 4] = static_cast<unsigned char>(hundredths & 0xFF);
                b[at + 5] = static_cast<unsigned char>(hundredths >> 8);
                frames++;
            }
            at += 2;
            skip_sub_blocks();
        } else if (b[at] == 0x2C && at + 10 < b.size()) {  // an image descriptor
            const unsigned char packed = b[at + 9];
            at += 10;
            if (packed & 0x80) at += 3u << ((packed & 7) + 1);  // a local colour table
            at++;                                               // the LZW minimum code size
            skip_sub_blocks();
        } else {
            return fail("an unknown GIF block at byte " + std::to_string(at));
        }
    }
    if (frames == 0) return fail("the GIF has no frame delays to set");
    if (std::fseek(f, 0, SEEK_SET) != 0 || std::fwrite(b.data(), 1, b.size(), f) != b.size() || std::fflush(f) != 0)
        return fail(std::strerror(errno));
    if (std::fclose(f) != 0) {
        *why = std::strerror(errno);
        return false;
    }
    return true;
}

int write_frames_rgb8(const char *path, const char *format_path, int w, int h, int frames, const unsigned char *rgb,
                      double fps, char *why, size_t why_size) {
    try {
        auto out = OIIO::ImageOutput::create(format_path);
        if (!out) {
            set_why(why, why_size, "OpenImageIO has no writer for it (" + OIIO::geterror() + ")");
            return 0;
        }
        if (!out->supports("multiimage") || !out->supports("appendsubimage")) {
            set_why(why, why_size, std::string(out->format_name()) + " holds one image, not an animation");
            return 0;
        }
        OIIO::ImageSpec spec = truthful(out->format_name(), w, h, rgb, nullptr).spec;
        // GIF keeps a frame's delay in hundredths of a second: 30 fps is 3/100
        // (set_gif_delays makes sure of it).
        const int fps_num = static_cast<int>(std::lround(fps * 1000));
        spec.attribute("FramesPerSecond", OIIO::TypeRational, std::vector<int>{fps_num, 1000}.data());
        spec.attribute("oiio:LoopCount", 0);  // for ever
        const size_t frame_bytes = static_cast<size_t>(w) * h * 3;
        for (int k = 0; k < frames; k++) {
            const bool ok = out->open(path, spec, k == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage) &&
                            out->write_image(OIIO::TypeDesc::UINT8, rgb + k * frame_bytes);
            if (!ok) {
                const std::string message = out->geterror();
                set_why(why, why_size, message.empty() ? std::string(std::strerror(errno)) : message);
                return 0;
            }
        }
        if (!out->close()) {
            const std::string message = out->geterror();
            set_why(why, why_size, message.empty() ? std::string(std::strerror(errno)) : message);
            return 0;
        }
        std::string gif_why;
        if (std::string(out->format_name()) == "gif" &&
            !set_gif_delays(path, std::max(1, static_cast<int>(std::lround(100.0 / fps))), &gif_why)) {
            set_why(why, why_size, "cannot set the GIF's frame delay: " + gif_why);
            return 0;
        }
        return 1;
    } catch (const std::exception &e) {
        set_why(why, why_size, e.what());
        return 0;
    }
}

int read_rgb8(const char *path, int *w, int *h, unsigned char **rgb, char *why, size_t why_size) {
    try {
        // Colours as stored: OpenImageIO would otherwise multiply them by alpha.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto in = OIIO::ImageInput::open(path, &config);
        if (!in) {
            std::string message = OIIO::geterror();
            set_why(why, why_size, message.empty() ? "not an image OpenImageIO can read" : message);
            return 0;
        }
        const OIIO::ImageSpec &spec = in->spec();
        if (spec.nchannels < 3) {
            set_why(why, why_size, "has " + std::to_string(spec.nchannels) + " channel(s); lightlab compares RGB images");
            return 0;
        }
        const size_t bytes = static_cast<size_t>(spec.width) * spec.height * 3;
        auto *pixels = static_cast<unsigned char *>(std::malloc(bytes ? bytes : 1));
        if (!pixels) {
            set_why(why, why_size, "out of memory");
            return 0;
        }
        // Light in linear light (OpenEXR, HDR, or a file that says
        // "Linear"): encoded with the sRGB curve, as a display shows it.
        const bool linear = linear_format(in->format_name()) ||
                            OIIO::Strutil::iequals(spec.get_string_attribute("oiio:ColorSpace"), "Linear");
        bool ok = false;
        if (linear) {
            std::vector<float> light(bytes);
            ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, light.data());
            for (size_t i = 0; ok && i < bytes; i++)
                pixels[i] = static_cast<unsigned char>(std::lround(linear_to_srgb(light[i]) * 255.0));
        } else {
            ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels);
        }
        if (!ok) {
            std::free(pixels);
            std::string message = in->geterror();
            set_why(why, why_size, message.empty() ? "cannot read its pixels" : message);
            return 0;
        }
        *w = spec.width;
        *h = spec.height;
        *rgb = pixels;
        return 1;
    } catch (const std::exception &e) {
        set_why(why, why_size, e.what());
        return 0;
    }
}

int compare_rgb8(const unsigned char *a, const unsigned char *b, int w, int h, int fail_lsb,
                 ll::CompareReport *r, char *why, size_t why_size) {
    try {
        OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
        const OIIO::ImageBuf ia(spec, const_cast<unsigned char *>(a)), ib(spec, const_cast<unsigned char *>(b));
        r->pixels = static_cast<long long>(w) * h;
        // OpenImageIO counts, per pixel, "warn" (some channel > warnthresh)
        // and "fail" (some channel > failthresh); half an LSB separates the steps.
        const double lsb = 1.0 / 255.0;
        auto differ = OIIO::ImageBufAlgo::compare(ia, ib, /*failthresh=*/1.5 * lsb, /*warnthresh=*/0.5 * lsb);
        r->identical = r->pixels - static_cast<long long>(differ.nwarn);
        r->beyond_one_lsb = static_cast<long long>(differ.nfail);
        auto custom = OIIO::ImageBufAlgo::compare(ia, ib, (fail_lsb + 0.5) * lsb, 0.5 * lsb);
        r->beyond_fail = static_cast<long long>(custom.nfail);
        r->max_error_lsb = static_cast<int>(std::lround(differ.maxerror / lsb));
        r->max_x = differ.maxx;
        r->max_y = differ.maxy;
        r->max_channel = differ.maxc;
        r->mean = differ.meanerror;
        r->rms = differ.rms_error;
        r->psnr = differ.PSNR;
        // (CompareResults::error only says that some pixel failed; a real
        // error is left on the images.)
        if (ia.has_error() || ib.has_error()) {
            set_why(why, why_size, ia.geterror() + ib.geterror());
            return 0;
        }
        return 1;
    } catch (const std::exception &e) {
        set_why(why, why_size, e.what());
        return 0;
    }
}

const LightlabOiioApi kApi = {LIGHTLAB_OIIO_ABI, sizeof(LightlabOiioApi), sizeof(ll::CompareReport),
                              writable_extensions, encode_rgb8, write_rgb8, write_frames_rgb8, read_rgb8,
                              compare_rgb8};

}  // namespace

extern "C" __attribute__((visibility("default"))) const LightlabOiioApi *lightlab_oiio_api(void) { return &kApi; }
