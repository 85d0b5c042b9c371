// Reading the framebuffer, writing and reading image files: PNG here through
// libpng (png.cpp), every other format through the OpenImageIO plugin.
#include "image.h"
#include "base/errors.h"
#include "dispatch/dispatch.h"
#include "oiio_plugin.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <csignal>
#include <ctime>
#include <memory>
#include <sys/stat.h>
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


// "(lightlab writes .png .avif .bmp ...)", for an error about an extension.
std::string extensions_hint(const std::vector<std::string> &extensions) {
    std::string list;
    for (const std::string &e : extensions) list += (list.empty() ? "" : " ") + e;
    return "(lightlab writes " + list + ")";
}

std::string extensions_hint() {
    try {
        return extensions_hint(writable_extensions());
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
        bool digits = !s.empty() && s.size() <= 20;
        for (char c : s) digits &= (c >= '0' && c <= '9');
        if (!digits)
            throw Error(kUsageError, "SOURCE_DATE_EPOCH=" + s +
                                         ": not a whole number of seconds since 1970-01-01 UTC (e.g. "
                                         "SOURCE_DATE_EPOCH=$(git log -1 --format=%ct), or unset it)");
        // Year 9999 at most: the four digits of the formats' dates.
        const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
        if (v > 253402300799ULL)
            throw Error(kUsageError, "SOURCE_DATE_EPOCH=" + s + ": later than the year 9999 (at most 253402300799)");
        seconds = static_cast<long long>(v);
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
        // A name without a directory is a file here, not a library-path search.
        candidates.push_back(std::strchr(env, '/') ? std::string(env) : "./" + std::string(env));
    } else {
        const std::string dir = executable_dir();
        if (!dir.empty()) candidates.push_back(dir + "/" + kPluginName);
#ifdef LIGHTLAB_OIIO_PLUGIN_PATH
        candidates.push_back(LIGHTLAB_OIIO_PLUGIN_PATH);
#endif
#ifdef LIGHTLAB_OIIO_INSTALLED_PATH
        candidates.push_back(LIGHTLAB_OIIO_INSTALLED_PATH);  // cmake --install's lib/lightlab/
#endif
    }
    std::string tried, why;
    for (const std::string &path : candidates) {
        tried += (tried.empty() ? "" : ", ") + path;
        if (access(path.c_str(), F_OK) != 0) continue;
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char *e = dlerror();
            why = e ? e : "dlopen failed";
            continue;
        }
        auto get = reinterpret_cast<const LightlabOiioApi *(*)()>(dlsym(handle, "lightlab_oiio_api"));
        const LightlabOiioApi *found = get ? get() : nullptr;
        if (!found) {
            why = path + " is not lightlab's plugin";
        } else if (found->abi != LIGHTLAB_OIIO_ABI || found->api_size != sizeof(LightlabOiioApi) ||
                   found->report_size != sizeof(CompareReport)) {
            why = path + " is from another lightlab version (interface " + std::to_string(found->abi) +
                  ", this program needs " + std::to_string(LIGHTLAB_OIIO_ABI) + ")";
        } else {
            api = found;
            return *api;
        }
    }
    if (why.empty()) why = "not found in " + tried;
    throw Error(kRuntimeFailure, what + ": needs OpenImageIO, which lightlab loads from " + kPluginName + " (" + why +
                                     "; build lightlab's lightlab-oiio target, which lands beside the programs, "
                                     "or set LIGHTLAB_OIIO_PLUGIN to the plugin's path)");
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
    const std::string ext = image_extension(path);
    if (ext.empty())
        throw Error(kUsageError, option + " " + path + ": no image extension " + extensions_hint());
    if (ext == "png") return;
    const std::string what = option + " " + path;
    oiio(what);  // the plugin, or a sentence saying why not
    const std::vector<std::string> extensions = writable_extensions();
    if (std::find(extensions.begin(), extensions.end(), "." + ext) == extensions.end()) {
        const size_t dot = path.rfind('.');
        throw Error(kUsageError,
                    what + ": unknown image extension '" + path.substr(dot) + "' " + extensions_hint(extensions));
    }
    file_datetime();  // a malformed SOURCE_DATE_EPOCH is refused before anything is rendered
}

// ---- writing a file so that nothing is lost --------------------------------
namespace {

// The temporary file being written, for the signal handler and the exit
// handler: a fixed buffer, since a signal handler may only call
// async-signal-safe functions (unlink, sigaction, raise).
char g_temp_path[PATH_MAX + 1];
volatile sig_atomic_t g_temp_active = 0;

const int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
struct sigaction g_previous[sizeof kCleanupSignals / sizeof kCleanupSignals[0]];
bool g_installed[sizeof kCleanupSignals / sizeof kCleanupSignals[0]];

extern "C" void remove_temp_and_die(int signal_number) {
    if (g_temp_active) unlink(g_temp_path);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(signal_number, &dfl, nullptr);
    raise(signal_number);  // delivered when this handler returns: the usual death by that signal
}

extern "C" void remove_temp_at_exit() {
    if (g_temp_active) unlink(g_temp_path);
}

// A temporary file beside the image, created exclusively (no file or link
// planted at its name is ever followed), removed on any failure, on
// SIGINT/SIGTERM/SIGHUP/SIGQUIT and at exit, until it is renamed into place.
class TempFile {
public:
    TempFile(const std::string &target, const std::string &what) : what_(what) {
        static const bool at_exit_registered = (std::atexit(remove_temp_at_exit), true);
        (void)at_exit_registered;
        const size_t slash = target.rfind('/');
        const std::string dir = slash == std::string::npos ? "" : target.substr(0, slash + 1);
        const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
        // ".<stem>.tmp<pid>[-n]<.ext>": the extension last (JPEG 2000's
        // writer chooses its codec by the name), the stem shortened so that
        // the name fits the directory's NAME_MAX.
        const size_t dot = base.rfind('.');
        const std::string ext = dot == std::string::npos || dot == 0 ? "" : base.substr(dot);
        std::string stem = base.substr(0, base.size() - ext.size());
        long name_max = pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
        if (name_max <= 0) name_max = 255;
        // The signals wait while the file is made and the handlers set, so
        // that no moment exists where the file is there and nobody would
        // remove it; one that came meanwhile arrives at the unblock below.
        sigset_t block, previous_mask;
        sigemptyset(&block);
        for (int s : kCleanupSignals) sigaddset(&block, s);
        sigprocmask(SIG_BLOCK, &block, &previous_mask);
        struct Unblock {
            sigset_t *mask;
            ~Unblock() { sigprocmask(SIG_SETMASK, mask, nullptr); }
        } unblock{&previous_mask};
        for (int attempt = 0; attempt < 100; attempt++) {
            const std::string tag = ".tmp" + std::to_string(getpid()) + (attempt ? "-" + std::to_string(attempt) : "");
            const size_t room = static_cast<size_t>(name_max) - 1 - tag.size() - ext.size();
            const std::string name = "." + stem.substr(0, std::min(stem.size(), room)) + tag + ext;
            path_ = dir + name;
            if (path_.size() > PATH_MAX) throw Error(kRuntimeFailure, what_ + ": cannot write the image (the path is too long)");
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
            if (fd_ >= 0) break;
            if (errno != EEXIST) throw Error(kRuntimeFailure, what_ + ": cannot write the image (" + std::strerror(errno) + ")");
        }
        if (fd_ < 0) throw Error(kRuntimeFailure, what_ + ": cannot write the image (no free temporary name)");
        std::memcpy(g_temp_path, path_.c_str(), path_.size() + 1);
        g_temp_active = 1;
        // Only where the signal would kill the program: a program's own
        // handler, or SIG_IGN (nohup), stays as it is.
        for (size_t i = 0; i < sizeof kCleanupSignals / sizeof kCleanupSignals[0]; i++) {
            struct sigaction now {};
            sigaction(kCleanupSignals[i], nullptr, &now);
            g_installed[i] = !(now.sa_flags & SA_SIGINFO) && now.sa_handler == SIG_DFL;
            if (!g_installed[i]) continue;
            struct sigaction mine {};
            mine.sa_handler = remove_temp_and_die;
            sigemptyset(&mine.sa_mask);
            sigaction(kCleanupSignals[i], &mine, &g_previous[i]);
        }
    }
    TempFile(const TempFile &) = delete;
    TempFile &operator=(const TempFile &) = delete;
    ~TempFile() {
        if (fd_ >= 0) ::close(fd_);
        if (g_temp_active) unlink(path_.c_str());
        g_temp_active = 0;
        for (size_t i = 0; i < sizeof kCleanupSignals / sizeof kCleanupSignals[0]; i++)
            if (g_installed[i]) sigaction(kCleanupSignals[i], &g_previous[i], nullptr);
    }
    const std::string &path() const { return path_; }
    int fd() const { return fd_; }

    // Every byte, then fsync and close, each checked: a full disk or a
    // failing device is a sentence, never a short file.
    void finish(const unsigned char *data, size_t size) {
        std::string why = data ? write_all(fd_, data, size) : "";
        if (why.empty() && ::fsync(fd_) != 0 && errno != EINVAL) why = std::strerror(errno);
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0 && why.empty()) why = std::strerror(errno);
        if (!why.empty()) fail(why);
    }

    [[noreturn]] void fail(const std::string &why) {
        throw Error(kRuntimeFailure, what_ + ": cannot write the image (" + why + ")");
    }

    // Renames the finished file over `target`; the old image stays until then.
    void commit(const std::string &target) {
        if (std::rename(path_.c_str(), target.c_str()) != 0)
            throw Error(kRuntimeFailure, what_ + ": cannot rename the finished image into place (" +
                                             std::strerror(errno) + ")");
        g_temp_active = 0;
    }

private:
    std::string what_, path_;
    int fd_ = -1;
};

}  // namespace

std::string resolve_output_path(const std::string &path) {
    // An output that is a symbolic link is written through it: the file it
    // names is replaced, and the link stays a link.
    std::string target = path;
    for (int depth = 0; depth < 40; depth++) {
        struct stat st {};
        if (lstat(target.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return target;
        char buf[PATH_MAX];
        const ssize_t n = readlink(target.c_str(), buf, sizeof buf - 1);
        if (n <= 0) return target;
        std::string link(buf, static_cast<size_t>(n));
        if (link[0] != '/') {
            const size_t slash = target.rfind('/');
            if (slash != std::string::npos) link = target.substr(0, slash + 1) + link;
        }
        target = link;
    }
    throw Error(kRuntimeFailure, path + ": too many levels of symbolic links");
}

void write_image(const Image &image, const std::string &path, const std::string &option) {
    const std::string what = option + " " + path;
    const std::string target = resolve_output_path(path);
    if (is_png_path(path)) {
        std::vector<unsigned char> bytes;
        TempFile tmp(target, what);
        const std::string why = encode_png(image, &bytes);
        if (!why.empty()) tmp.fail(why);
        tmp.finish(bytes.data(), bytes.size());
        tmp.commit(target);
        return;
    }
    const LightlabOiioApi &api = oiio(what);
    const std::string date = file_datetime();
    TempFile tmp(target, what);
    char why[1024] = "";
    unsigned char *bytes = nullptr;
    size_t size = 0;
    const int encoded = api.encode_rgb8(path.c_str(), image.width, image.height, image.rgb.data(), date.c_str(),
                                        &bytes, &size, why, sizeof why);
    if (encoded == 1) {
        std::unique_ptr<unsigned char, decltype(&std::free)> owned(bytes, &std::free);
        tmp.finish(bytes, size);
    } else if (encoded == 0) {
        tmp.fail(why[0] ? why : "OpenImageIO's writer failed");
    } else {
        // This format's writer only writes files (libheif's, FITS): let it,
        // then read the file back at its size, since such a writer may not
        // check its writes.
        if (!api.write_rgb8(tmp.path().c_str(), path.c_str(), image.width, image.height, image.rgb.data(),
                            date.c_str(), why, sizeof why))
            tmp.fail(why[0] ? why : std::strerror(errno));
        int w = 0, h = 0;
        unsigned char *back = nullptr;
        if (!api.read_rgb8(tmp.path().c_str(), &w, &h, &back, why, sizeof why))
            tmp.fail(std::string("the file written does not read back: ") + why);
        std::free(back);
        if (w != image.width || h != image.height) tmp.fail("the file written does not read back at its size");
        tmp.finish(nullptr, 0);
    }
    tmp.commit(target);
}

void write_animation(const std::vector<Image> &frames, const std::string &path, double fps,
                     const std::string &option) {
    const std::string what = option + " " + path;
    const std::string target = resolve_output_path(path);
    const LightlabOiioApi &api = oiio(what);
    const int w = frames.at(0).width, h = frames.at(0).height;
    std::vector<unsigned char> all;
    all.reserve(frames.size() * frames[0].rgb.size());
    for (const Image &f : frames) all.insert(all.end(), f.rgb.begin(), f.rgb.end());
    TempFile tmp(target, what);
    char why[1024] = "";
    if (!api.write_frames_rgb8(tmp.path().c_str(), path.c_str(), w, h, static_cast<int>(frames.size()), all.data(),
                               fps, why, sizeof why))
        tmp.fail(why[0] ? why : std::strerror(errno));
    // OpenImageIO's writers write files unchecked: read the first frame back.
    int rw = 0, rh = 0;
    unsigned char *back = nullptr;
    if (!api.read_rgb8(tmp.path().c_str(), &rw, &rh, &back, why, sizeof why))
        tmp.fail(std::string("the file written does not read back: ") + why);
    std::free(back);
    if (rw != w || rh != h) tmp.fail("the file written does not read back at its size");
    tmp.finish(nullptr, 0);
    tmp.commit(target);
}

Image box_downsample(const Image &image, int n) {
    Image out;
    out.width = image.width / n;
    out.height = image.height / n;
    out.rgb.resize(static_cast<size_t>(out.width) * out.height * 3);
    const int area = n * n;
    for (int y = 0; y < out.height; y++)
        for (int x = 0; x < out.width; x++)
            for (int k = 0; k < 3; k++) {
                int sum = 0;
                for (int j = 0; j < n; j++)
                    for (int i = 0; i < n; i++)
                        sum += image.rgb[((static_cast<size_t>(y) * n + j) * image.width + x * n + i) * 3 + k];
                out.rgb[(static_cast<size_t>(y) * out.width + x) * 3 + k] = static_cast<unsigned char>((sum + area / 2) / area);
            }
    return out;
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

void check_output_path(const std::string &path, const std::string &option) {
    check_image_extension(path, option);  // the extension decides the format
    // A symbolic link is written through: its target's directory is the one
    // that must take the new file.
    const std::string target = resolve_output_path(path);
    const size_t slash = target.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : target.substr(0, slash));
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    long name_max = pathconf(dir.c_str(), _PC_NAME_MAX);
    if (name_max <= 0) name_max = 255;
    if (static_cast<long>(base.size()) > name_max)
        throw Error(kUsageError, option + " " + path + ": the file name is " + std::to_string(base.size()) +
                                     " bytes long; the directory takes at most " + std::to_string(name_max));
    struct stat st {};
    if (stat(dir.c_str(), &st) != 0)
        throw Error(kRuntimeFailure, option + " " + path + ": directory " + dir +
                                         " does not exist (create it first)");
    if (!S_ISDIR(st.st_mode))
        throw Error(kRuntimeFailure, option + " " + path + ": " + dir + " is not a directory");
    if (access(dir.c_str(), W_OK) != 0)
        throw Error(kRuntimeFailure, option + " " + path + ": directory " + dir +
                                         " is not writable (" + std::strerror(errno) + ")");
    struct stat fst {};
    if (stat(path.c_str(), &fst) == 0 && S_ISDIR(fst.st_mode))
        throw Error(kRuntimeFailure, option + " " + path + ": is a directory");
}

}  // namespace ll
