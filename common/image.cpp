// Reading the framebuffer, writing and reading image files: PNG here through
// libpng (png.cpp), every other format through the OpenImageIO plugin.
#include "image.h"

#include "oiio_plugin.h"
#include "runtime.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

namespace ll {

namespace {

const char kPluginName[] = "liblightlab-oiio.so";

std::string executable_dir() {
    char buf[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return "";
    std::string exe(buf, static_cast<size_t>(n));
    const size_t slash = exe.rfind('/');
    return slash == std::string::npos ? "" : exe.substr(0, slash);
}

std::string extension_of(const std::string &path) {
    const size_t slash = path.rfind('/');
    const size_t dot = path.rfind('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot + 1);
    for (char &c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

// "(lightlab writes .png .avif .bmp ...)", for an error about an extension.
std::string extensions_hint() {
    try {
        std::string list;
        for (const std::string &e : writable_extensions()) list += (list.empty() ? "" : " ") + e;
        return "(lightlab writes " + list + ")";
    } catch (const Error &e) {
        return "(lightlab writes .png; other formats need OpenImageIO's plugin, which did not load)";
    }
}

// The date written into formats that store one (TIFF, OpenEXR, DPX), as
// "YYYY:MM:DD HH:MM:SS" UTC: SOURCE_DATE_EPOCH when it is set (the
// reproducible-builds convention), else the epoch itself, so that the same
// image always gives the same bytes; the clock never.
std::string file_datetime() {
    const char *env = std::getenv("SOURCE_DATE_EPOCH");
    long long seconds = 0;
    if (env) {
        const std::string s = env;
        bool digits = !s.empty() && s.size() <= 12;
        for (char c : s) digits &= (c >= '0' && c <= '9');
        // Year 9999 at most: the four digits of the format.
        if (!digits || (seconds = std::atoll(s.c_str())) > 253402300799LL)
            throw Error(kUsageError, "SOURCE_DATE_EPOCH=" + s +
                                         ": not a whole number of seconds since 1970-01-01 UTC (e.g. "
                                         "SOURCE_DATE_EPOCH=$(git log -1 --format=%ct), or unset it)");
    }
    const time_t t = static_cast<time_t>(seconds);
    struct tm utc {};
    gmtime_r(&t, &utc);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &utc);
    return buf;
}

}  // namespace

// The plugin, opened on first use. Looked for where LIGHTLAB_OIIO_PLUGIN
// says, else beside the executable (lightlab's bin/, or an installed copy),
// else where this build put it (a student's project keeps it in its own
// build tree). `what` is the sentence's subject when it can't be opened.
const LightlabOiioApi &oiio(const std::string &what) {
    static const LightlabOiioApi *api = nullptr;
    if (api) return *api;
    std::vector<std::string> candidates;
    if (const char *env = std::getenv("LIGHTLAB_OIIO_PLUGIN"); env && *env) {
        candidates.push_back(env);
    } else {
        const std::string dir = executable_dir();
        if (!dir.empty()) candidates.push_back(dir + "/" + kPluginName);
#ifdef LIGHTLAB_OIIO_PLUGIN_PATH
        candidates.push_back(LIGHTLAB_OIIO_PLUGIN_PATH);
#endif
    }
    std::string why = "not found";
    for (const std::string &path : candidates) {
        if (access(path.c_str(), F_OK) != 0) continue;
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char *e = dlerror();
            why = e ? e : "dlopen failed";
            continue;
        }
        auto get = reinterpret_cast<const LightlabOiioApi *(*)()>(dlsym(handle, "lightlab_oiio_api"));
        const LightlabOiioApi *found = get ? get() : nullptr;
        if (!found || found->abi != LIGHTLAB_OIIO_ABI) {
            why = path + " is from another lightlab build";
            continue;
        }
        api = found;
        return *api;
    }
    throw Error(kRuntimeFailure, what + ": needs OpenImageIO, which lightlab loads from " + kPluginName + " (" + why +
                                     "; rebuild lightlab with libopenimageio-dev installed, or set "
                                     "LIGHTLAB_OIIO_PLUGIN to the plugin's path)");
}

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

std::vector<std::string> writable_extensions() {
    std::vector<std::string> list = {".png"};
    std::string names = oiio("listing the image formats").writable_extensions();
    for (size_t at = 0; at < names.size();) {
        size_t end = names.find(' ', at);
        if (end == std::string::npos) end = names.size();
        const std::string e = names.substr(at, end - at);
        if (!e.empty() && e != "png") list.push_back("." + e);
        at = end + 1;
    }
    return list;
}

void check_image_extension(const std::string &path, const std::string &option) {
    const std::string ext = extension_of(path);
    if (ext.empty())
        throw Error(kUsageError, option + " " + path + ": no image extension " + extensions_hint());
    if (ext == "png") return;
    const std::string what = option + " " + path;
    oiio(what);  // the plugin, or a sentence saying why not
    bool known = false;
    for (const std::string &e : writable_extensions()) known |= (e == "." + ext);
    if (!known) {
        const size_t dot = path.rfind('.');
        throw Error(kUsageError, what + ": unknown image extension '" + path.substr(dot) + "' " + extensions_hint());
    }
    file_datetime();  // a malformed SOURCE_DATE_EPOCH is refused before anything is rendered
}

void write_image(const Image &image, const std::string &path, const std::string &option) {
    // A temporary name in the same directory, so that rename is atomic, and
    // with the same extension last: some writers (JPEG 2000's) choose their
    // codec by the name they are given.
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = base.rfind('.');
    const std::string tmp = dir + "." + base.substr(0, dot) + ".tmp" + std::to_string(getpid()) +
                            (dot == std::string::npos ? "" : base.substr(dot));
    auto fail = [&](const std::string &why) {
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, option + " " + path + ": cannot write the image (" + why + ")");
    };

    if (is_png_path(path)) {
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd < 0) fail(std::strerror(errno));
        std::string why = write_png(image, fd);
        if (::close(fd) != 0 && why.empty()) why = std::strerror(errno);
        if (!why.empty()) fail(why);
    } else {
        const std::string date = file_datetime();
        char why[1024] = "";
        if (!oiio(option + " " + path)
                 .write_rgb8(tmp.c_str(), path.c_str(), image.width, image.height, image.rgb.data(), date.c_str(),
                             why, sizeof why))
            fail(why[0] ? why : std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, option + " " + path + ": cannot rename the finished image into place (" + why + ")");
    }
}

Image read_image(const std::string &path) {
    Image img;
    std::string why;
    if (is_png_path(path)) {
        why = read_png(path, &img);
    } else {
        char buf[1024] = "";
        unsigned char *rgb = nullptr;
        if (oiio("reading " + path).read_rgb8(path.c_str(), &img.width, &img.height, &rgb, buf, sizeof buf)) {
            img.rgb.assign(rgb, rgb + static_cast<size_t>(img.width) * img.height * 3);
            std::free(rgb);
        } else {
            why = buf[0] ? buf : "unreadable";
        }
    }
    if (!why.empty()) throw Error(kUsageError, path + ": cannot read it as an image (" + why + ")");
    return img;
}

}  // namespace ll
