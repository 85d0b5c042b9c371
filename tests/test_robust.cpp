// test_robust: nothing lost, nothing crashes, whatever the program or the
// machine does. Each case failed before lightlab handled it:
//  - a program that ends itself (exit in display, before or after its swap)
//    or forgets a glEnd: no crash on any backend, and either the image or a
//    sentence saying why there is none;
//  - out of memory at 16384x16384 (ulimit -v): one sentence, no crash;
//  - a full disk (simulated with ulimit -f, as any user can): the old image
//    kept, one sentence, no temporary file, in PNG and OpenImageIO formats;
//  - SIGINT, SIGTERM, SIGHUP while the image is being written: the old image
//    kept and no temporary file; the process still dies of that signal;
//  - an output path that is a symlink is written through; a link planted at
//    the temporary name is never followed; a 251-byte name works;
//  - lightlab-diff on hostile PNGs (truncated, a huge claimed size, alpha)
//    answers in one line, or compares the colours as stored;
//  - absurd GL calls where Mesa itself crashes or reads outside the
//    program's arrays (tests/absurd/): the reference survives each, and
//    freeglut's refusals of negative slices are sentences.
#include "support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fcntl.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

using lltest::slurp;

void put(const std::string &path, const std::string &content) { std::ofstream(path, std::ios::binary) << content; }

using lltest::expect_one_line;

// bash, for what only a shell sets up: ulimit, an ignored signal, $$.
lltest::Result sh(const std::string &script, const std::string &cwd) {
    return lltest::run({"/bin/bash", "-c", script}, cwd);
}

TEST(Robust, ExitInsideTheMainLoopNeverCrashes) {
    const std::string dir = lltest::fresh_dir("robust/exit");
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        // Five times: the crash this guards against (Mesa's exit handlers
        // running before the context's destruction) was 5 in 5 on osmesa.
        for (int i = 0; i < 5; i++) {
            auto r = lltest::run({lltest::bin("exit-in-display"), "--backend", backend, "--output", dir + "/e.png"},
                                 dir, {}, 30);
            EXPECT_FALSE(r.timed_out) << "hung at exit";
            EXPECT_EQ(r.exit_code, 1);
            expect_one_line(r, "exit-in-display", "not written: the program called exit() before its first frame");
        }
        EXPECT_TRUE(lltest::list_dir(dir).empty());
        // exit() right after the swap: the frame was shown, so it is saved.
        auto r = lltest::run({lltest::bin("exit-after-swap"), "--backend", backend, "--output", dir + "/s.png"}, dir,
                             {}, 30);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.signal, 0);
        const ll::Image img = lltest::load(dir + "/s.png");
        int rgb[3];
        lltest::pixel(img, 32, 32, rgb);  // inside the yellow triangle
        EXPECT_EQ(rgb[0], 255);
        EXPECT_EQ(rgb[2], 0);
        lltest::pixel(img, 2, 2, rgb);  // the blue clear colour
        EXPECT_EQ(rgb[2], 255);
        EXPECT_EQ(rgb[0], 0);
        unlink((dir + "/s.png").c_str());
        // A glEnd forgotten: GL cannot read the frame back inside glBegin/glEnd,
        // so lightlab ends the primitive (which then draws) and warns.
        auto m = lltest::run({lltest::bin("missing-glend"), "--backend", backend, "--output", dir + "/m.png"}, dir,
                             {}, 30);
        EXPECT_EQ(m.exit_code, 0);
        expect_one_line(m, "missing-glend",
                        "warning: glutSwapBuffers: reached between glBegin and glEnd (a glEnd is missing?): lightlab "
                        "called glEnd to read the frame back, so the image shows the open primitive");
        const ll::Image mg = lltest::load(dir + "/m.png");
        lltest::pixel(mg, 32, 32, rgb);  // inside the triangle: white, the current colour
        EXPECT_EQ(rgb[0], 255);
        EXPECT_EQ(rgb[2], 255);
        lltest::pixel(mg, 2, 2, rgb);  // the green clear colour
        EXPECT_EQ(rgb[0], 0);
        EXPECT_EQ(rgb[1], 128);
        unlink((dir + "/m.png").c_str());
        auto quiet = lltest::run(
            {lltest::bin("missing-glend"), "--backend", backend, "--quiet", "--output", dir + "/m.png"}, dir, {}, 30);
        EXPECT_EQ(quiet.exit_code, 0);
        EXPECT_EQ(quiet.err, "");
        unlink((dir + "/m.png").c_str());
        EXPECT_TRUE(lltest::list_dir(dir).empty());
    }
}

TEST(Robust, AFrameNotShownIsAWarning) {
    // A display callback that returns without glutSwapBuffers (GLUT_DOUBLE)
    // or without glFlush (GLUT_SINGLE): freeglut's window would show none of
    // it. Every backend writes the frame, exits 0 and says so in one warning
    // line; --quiet silences it.
    const std::string dir = lltest::fresh_dir("robust/never-swaps");
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        for (const std::string mode : {"double", "single"}) {
            SCOPED_TRACE(mode);
            const std::string out = dir + "/" + backend + "-" + mode + ".png";
            auto r = lltest::run({lltest::bin("never-swaps"), mode, "--backend", backend, "--output", out}, dir, {}, 30);
            EXPECT_EQ(r.exit_code, 0) << r.err;
            expect_one_line(r, "never-swaps",
                            mode == "double" ? "warning: the display callback returned without glutSwapBuffers: "
                                               "under GLUT_DOUBLE freeglut's window shows none of this frame"
                                             : "warning: the display callback returned without glFlush or glFinish: "
                                               "under GLUT_SINGLE a window may show none of this frame");
            const ll::Image img = lltest::load(out);
            int rgb[3];
            lltest::pixel(img, 32, 32, rgb);  // the yellow square the callback drew
            EXPECT_EQ(rgb[0], 255);
            EXPECT_EQ(rgb[2], 51);
            auto q = lltest::run({lltest::bin("never-swaps"), mode, "--backend", backend, "--quiet", "--output", out},
                                 dir, {}, 30);
            EXPECT_EQ(q.exit_code, 0) << q.err;
            EXPECT_EQ(q.err, "") << "--quiet leaves warnings out";
        }
    }
}

TEST(Robust, TeachingAssistantsWarnings) {
    // Three warnings a teaching assistant would give, each once and alone,
    // on every backend; none for the scene done right (state in a display
    // list, glPushAttrib/glPopAttrib) or for a glScalef only compiled; and
    // --quiet silences them.
    const std::string dir = lltest::fresh_dir("robust/ta-warnings");
    const std::pair<const char *, const char *> cases[] = {
        {"no-light", "warning: GL_LIGHTING is enabled with no light enabled"},
        {"no-normal", "warning: a lit draw with no normal ever given"},
        {"scale", "warning: a lit draw under a modelview glScale changed, with neither GL_NORMALIZE nor "
                  "GL_RESCALE_NORMAL enabled"},
        {"clean", nullptr},
        {"compiled", nullptr},
    };
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        for (const auto &[which, message] : cases) {
            SCOPED_TRACE(which);
            auto r = lltest::run({lltest::bin("ta-warnings"), which, "--backend", backend, "--output", dir + "/t.png"},
                                 dir, {}, 30);
            EXPECT_EQ(r.exit_code, 0) << r.err;
            if (message) expect_one_line(r, "ta-warnings", message);
            else EXPECT_EQ(r.err, "");
            auto q = lltest::run(
                {lltest::bin("ta-warnings"), which, "--backend", backend, "--quiet", "--output", dir + "/t.png"}, dir,
                {}, 30);
            EXPECT_EQ(q.err, "");
        }
    }
}

TEST(Robust, FreeglutCallsOffscreen) {
    // freeglut's other callbacks and window calls are accepted offscreen:
    // nothing fires, the frame is written, and the program ends (its own
    // glutMainLoopEvent loop too, which runs what glutMainLoop runs).
    const std::string dir = lltest::fresh_dir("robust/freeglut-calls");
    for (const std::string mode : {"main-loop", "event-loop"}) {
        SCOPED_TRACE(mode);
        const std::string out = dir + "/" + mode + ".png";
        auto r = lltest::run({lltest::bin("freeglut-events"), mode, "--backend", lltest::headless(), "--output", out});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(r.out, "window 1, close action 1\n");  // no event line: offscreen has no events
        EXPECT_TRUE(r.err.empty()) << r.err;
        const ll::Image img = lltest::load(out);
        ASSERT_EQ(img.width, 64);
        EXPECT_EQ(img.rgb[0], 0);
        EXPECT_EQ(img.rgb[1], 128);
        EXPECT_EQ(img.rgb[2], 255);
    }
}

TEST(Robust, OffscreenTimeIsVirtual) {
    // clock-colour waits 50 ms, then clears to a grey of GLUT_ELAPSED_TIME:
    // offscreen that is 0 on every backend and every run, so the image is
    // black, byte for byte the same each time.
    const std::string dir = lltest::fresh_dir("robust/virtual-time");
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        for (int run = 0; run < 2; run++) {
            const std::string out = dir + "/" + backend + std::to_string(run) + ".png";
            auto r = lltest::run({lltest::bin("clock-colour"), "--backend", backend, "--output", out});
            ASSERT_EQ(r.exit_code, 0) << r.err;
            const ll::Image img = lltest::load(out);
            long long lit = 0;
            for (unsigned char v : img.rgb) lit += v != 0;
            EXPECT_EQ(lit, 0) << out << ": the clock was not at 0";
        }
    }
}

// Virtual time offscreen: frame k of --frames N is at
// k/F seconds; in each frame freeglut's order: the timers due (each at its
// due time), the display callback when a redisplay is pending, then idle.
// animated's timer (every 50 ms) moves a square and posts a redisplay.
TEST(VirtualTime, TimersIdleAndFramesInGlutsOrder) {
    const std::string dir = lltest::fresh_dir("robust/animated");
    const std::string expected =
        "display at 0\nidle 1 at 0\n"
        "timer 1 at 50\ntimer 2 at 100\ndisplay at 100\nidle 2 at 100\n"
        "timer 3 at 150\ntimer 4 at 200\ndisplay at 200\nidle 3 at 200\n"
        "timer 5 at 250\ntimer 6 at 300\ndisplay at 300\nidle 4 at 300\n"
        "timer 7 at 350\ntimer 8 at 400\ndisplay at 400\n";
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        SCOPED_TRACE(backend);
        std::vector<std::string> first;
        for (int run = 0; run < 2; run++) {
            const std::string sub = dir + "/" + backend + std::to_string(run);
            mkdir(sub.c_str(), 0755);
            auto r = lltest::run({lltest::bin("animated"), "--backend", backend, "--frames", "5", "--fps", "10",
                                  "--output", sub + "/frame-%03d.png"});
            ASSERT_EQ(r.exit_code, 0) << r.err;
            EXPECT_EQ(r.out, expected);
            EXPECT_EQ(r.err, "");
            std::vector<std::string> files = lltest::list_dir(sub);
            std::sort(files.begin(), files.end());
            ASSERT_EQ(files, (std::vector<std::string>{"frame-000.png", "frame-001.png", "frame-002.png",
                                                       "frame-003.png", "frame-004.png"}));
            std::vector<std::string> bytes;
            for (int k = 0; k < 5; k++) {
                const std::string f = sub + "/" + files[k];
                bytes.push_back(lltest::slurp(f));
                // The square, 8 pixels wide, starts at x = 0 in frame 0 and
                // moves 4 pixels a timer: 2 timers a frame.
                const ll::Image img = lltest::load(f);
                int rgb[3];
                lltest::pixel(img, 8 * k + 4, 16, rgb);
                EXPECT_EQ(rgb[0], 255) << f << ": no square at x = " << 8 * k + 4;
                lltest::pixel(img, 8 * k + 12, 16, rgb);
                EXPECT_EQ(rgb[0], 0) << f << ": the square is wider than it is";
                if (k > 0) {
                    lltest::pixel(img, 8 * k - 4, 16, rgb);
                    EXPECT_EQ(rgb[0], 0) << f << ": the square did not move";
                }
            }
            if (run == 0) first = bytes;
            else EXPECT_EQ(bytes, first) << "a second run gave other bytes";
        }
    }
}

// Without a frame number --output holds the last frame; a program that
// posts no redisplay keeps its first image in every frame, as a window
// keeps showing it; the clock still runs for its timers.
TEST(VirtualTime, TheLastFrameAndNoRedisplay) {
    const std::string dir = lltest::fresh_dir("robust/animated-last");
    for (const std::string &backend : {lltest::headless(), std::string("reference")}) {
        SCOPED_TRACE(backend);
        auto last = lltest::run({lltest::bin("animated"), "--backend", backend, "--frames", "5", "--fps", "10",
                                 "--output", dir + "/last.png"});
        ASSERT_EQ(last.exit_code, 0) << last.err;
        auto fourth = lltest::run({lltest::bin("animated"), "--backend", backend, "--frames", "5", "--fps", "10",
                                   "--output", dir + "/f%d.png"});
        ASSERT_EQ(fourth.exit_code, 0) << fourth.err;
        EXPECT_EQ(lltest::slurp(dir + "/last.png"), lltest::slurp(dir + "/f4.png"));
        auto still = lltest::run({lltest::bin("animated"), "still", "--backend", backend, "--frames", "3", "--fps",
                                  "10", "--output", dir + "/still%d.png"});
        ASSERT_EQ(still.exit_code, 0) << still.err;
        EXPECT_EQ(still.out, "display at 0\nidle 1 at 0\ntimer 1 at 50\ntimer 2 at 100\nidle 2 at 100\n"
                             "timer 3 at 150\ntimer 4 at 200\n");
        EXPECT_EQ(lltest::slurp(dir + "/still0.png"), lltest::slurp(dir + "/still2.png"));
        EXPECT_EQ(lltest::slurp(dir + "/still0.png"), lltest::slurp(dir + "/f0.png"));
        for (const char *f : {"/last.png", "/f0.png", "/f1.png", "/f2.png", "/f3.png", "/f4.png", "/still0.png",
                              "/still1.png", "/still2.png"})
            unlink((dir + f).c_str());
    }
}

// --output ending .gif with --frames N: one animated GIF of the N frames at
// --fps, the same bytes every run. OpenImageIO's GIF reader composes a
// later frame wrongly when asked for it alone (measured: frame 2 of this
// file on OpenImageIO 2.4, which an independent decoder reads right), so
// the test reads frame 0 through it and counts the frames' graphic control
// blocks (one a frame, holding its delay: 10 hundredths at 10 fps).
TEST(VirtualTime, AnAnimatedGif) {
    const std::string dir = lltest::fresh_dir("robust/animated-gif");
    for (const std::string &backend : {lltest::headless(), std::string("reference")}) {
        SCOPED_TRACE(backend);
        for (const char *name : {"/a.gif", "/b.gif"}) {
            auto r = lltest::run({lltest::bin("animated"), "--backend", backend, "--frames", "10", "--fps", "10",
                                  "--output", dir + name});
            ASSERT_EQ(r.exit_code, 0) << r.err;
        }
        auto first = lltest::run({lltest::bin("animated"), "--backend", backend, "--output", dir + "/first.png"});
        ASSERT_EQ(first.exit_code, 0) << first.err;
        const std::string gif = lltest::slurp(dir + "/a.gif");
        EXPECT_EQ(gif, lltest::slurp(dir + "/b.gif")) << "two runs, other bytes";
        EXPECT_EQ(gif.substr(0, 6), "GIF89a");
        int frames = 0;
        for (size_t at = gif.find("\x21\xF9\x04"); at != std::string::npos; at = gif.find("\x21\xF9\x04", at + 1)) {
            frames++;
            EXPECT_EQ(static_cast<unsigned char>(gif[at + 4]), 10) << "a frame's delay, in hundredths";
        }
        EXPECT_EQ(frames, 10);
        const ll::Image a = lltest::load(dir + "/a.gif"), f = lltest::load(dir + "/first.png");
        EXPECT_EQ(a.rgb, f.rgb) << "frame 0 of the GIF is not the program's first frame";
        for (const char *n : {"/a.gif", "/b.gif", "/first.png"}) unlink((dir + n).c_str());
    }
}

TEST(Robust, OutOfMemoryIsASentence) {
    const std::string dir = lltest::fresh_dir("robust/memory");
    // 16384x16384 needs 1 GiB for the colour buffer alone; 1.5 GiB of address
    // space leaves Mesa room to start and none to render. Through OSMesa,
    // whose buffer lightlab allocates; egl's pbuffer stops at 4096x4096 and is
    // Mesa's to allocate, and under a limit that small Mesa 26.2 itself
    // crashes (SIGSEGV inside Mesa, measured), so without OSMesa the Mesa half
    // cannot be asked and says so.
    std::vector<std::string> backends = {"reference"};
    if (lltest::headless() == "osmesa") backends.insert(backends.begin(), "osmesa");
    else std::printf("not run on Mesa: this machine has no osmesa backend, and egl's pbuffer is Mesa's to allocate\n");
    for (const std::string &backend : backends) {
        auto r = sh("ulimit -v 1500000; exec '" + lltest::bin("spotlight") + "' --backend " + backend +
                        " --size 16384x16384 --output big.png",
                    dir);
        SCOPED_TRACE(backend);
        EXPECT_EQ(r.exit_code, 1);
        expect_one_line(r, "spotlight", "out of memory");
        EXPECT_TRUE(lltest::list_dir(dir).empty());
    }
}

TEST(Robust, AFullDiskKeepsTheOldImage) {
    const std::string dir = lltest::fresh_dir("robust/full");
    // ulimit -f caps a file at 8 KiB, as a full disk would; with SIGXFSZ
    // ignored a write past it fails with EFBIG, as one past a full disk
    // fails with ENOSPC. A 1000x1000 figure is larger in every format (WebP,
    // the smallest, takes 14 KB).
    for (const std::string ext : {"png", "jpg", "bmp", "tga", "tif", "exr", "webp"}) {
        SCOPED_TRACE(ext);
        const std::string file = "f." + ext;
        put(dir + "/" + file, "the old image");
        auto r = sh("trap '' XFSZ; ulimit -f 8; exec '" + lltest::bin("spotlight") +
                        "' --backend reference --size 1000x1000 --output " + file,
                    dir);
        EXPECT_EQ(r.exit_code, 1);
        expect_one_line(r, "spotlight", "--output " + file + ": cannot write the image (File too large)");
        EXPECT_EQ(slurp(dir + "/" + file), "the old image");
        EXPECT_EQ(lltest::list_dir(dir), std::vector<std::string>{file}) << "a temporary file was left";
        unlink((dir + "/" + file).c_str());
    }
}

TEST(Robust, SignalsWhileWritingLeaveNoTemporaryFile) {
    const std::string dir = lltest::fresh_dir("robust/signals");
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        SCOPED_TRACE(strsignal(sig));
        put(dir + "/keep.png", "the old image");
        // 6000x6000: about a second of rendering and encoding on the reference.
        pid_t pid = fork();
        if (pid == 0) {
            if (chdir(dir.c_str()) != 0) _exit(126);
            int null = open("/dev/null", O_WRONLY);
            dup2(null, 2);
            execl(lltest::bin("spotlight").c_str(), "spotlight", "--backend", "reference", "--size", "6000x6000",
                  "--output", "keep.png", static_cast<char *>(nullptr));
            _exit(127);
        }
        // The temporary file appears when writing starts: signal then.
        bool seen = false;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!seen && std::chrono::steady_clock::now() < deadline) {
            for (const auto &n : lltest::list_dir(dir)) seen |= n.find(".tmp") != std::string::npos;
            if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        EXPECT_TRUE(seen) << "the temporary file never appeared";
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
        EXPECT_EQ(slurp(dir + "/keep.png"), "the old image");
        EXPECT_EQ(lltest::list_dir(dir), std::vector<std::string>{"keep.png"}) << "a temporary file was left";
    }
}

TEST(Robust, OutputPaths) {
    const std::string dir = lltest::fresh_dir("robust/paths");
    const std::string spotlight = lltest::bin("spotlight");
    // Through a symbolic link: the target is replaced, the link stays.
    put(dir + "/target.png", "old");
    ASSERT_EQ(symlink("target.png", (dir + "/link.png").c_str()), 0);
    auto r = lltest::run({spotlight, "--backend", "reference", "--size", "32x32", "--output", "link.png"}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(lstat((dir + "/link.png").c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced by a file";
    EXPECT_EQ(lltest::load(dir + "/target.png").width, 32);

    // A link planted at the temporary name ($$ is the program's pid after
    // exec) is not followed: its target is untouched.
    put(dir + "/victim.txt", "untouched");
    r = sh("ln -s victim.txt .z.tmp$$.png; exec '" + spotlight + "' --backend reference --size 8x8 --output z.png",
           dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(dir + "/victim.txt"), "untouched");
    EXPECT_EQ(lltest::load(dir + "/z.png").width, 8);

    // A 251-byte stem (255 with ".png"): the temporary name is shortened.
    const std::string longest = std::string(251, 'l') + ".png";
    r = lltest::run({spotlight, "--backend", "reference", "--size", "8x8", "--output", longest}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(lltest::load(dir + "/" + longest).width, 8);
}

// A PNG written by hand: RGBA, or a header claiming `w` x `h` with no data.
void write_rgba_png(const std::string &path, int w, int h, const unsigned char rgba[4]) {
    FILE *f = std::fopen(path.c_str(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    std::vector<unsigned char> row(static_cast<size_t>(w) * 4);
    for (int x = 0; x < w; x++) std::memcpy(&row[static_cast<size_t>(x) * 4], rgba, 4);
    for (int y = 0; y < h; y++) png_write_row(png, row.data());
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
}

TEST(Robust, LightlabDiffOnHostileImages) {
    const std::string dir = lltest::fresh_dir("robust/diff");
    const std::string diff = lltest::bin("lightlab-diff");
    const unsigned char opaque[4] = {200, 100, 50, 255}, half[4] = {200, 100, 50, 128};
    write_rgba_png(dir + "/opaque.png", 16, 16, opaque);
    write_rgba_png(dir + "/half.png", 16, 16, half);
    // Alpha is not multiplied in: the colours as stored are equal.
    auto r = lltest::run({diff, dir + "/opaque.png", dir + "/half.png"});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;

    // Truncated: one line, exit 2.
    const std::string whole = slurp(dir + "/opaque.png");
    put(dir + "/cut.png", whole.substr(0, whole.size() / 2));
    r = lltest::run({diff, dir + "/opaque.png", dir + "/cut.png"});
    EXPECT_EQ(r.exit_code, 2);
    expect_one_line(r, "lightlab-diff", "cut.png: cannot read it as an image");

    // A header claiming 30000x30000 pixels and no data: refused at once,
    // before 2.7 GB of rows are allocated.
    std::string huge = whole.substr(0, 33);  // signature and IHDR
    const unsigned char side[4] = {0x00, 0x00, 0x75, 0x30};
    huge.replace(16, 4, reinterpret_cast<const char *>(side), 4);
    huge.replace(20, 4, reinterpret_cast<const char *>(side), 4);
    const uLong crc = crc32(crc32(0, nullptr, 0), reinterpret_cast<const Bytef *>(huge.data() + 12), 17);
    for (int i = 0; i < 4; i++) huge[29 + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xff);
    put(dir + "/huge.png", huge + whole.substr(33));
    const auto t0 = std::chrono::steady_clock::now();
    r = lltest::run({diff, dir + "/opaque.png", dir + "/huge.png"});
    EXPECT_EQ(r.exit_code, 2);
    expect_one_line(r, "lightlab-diff", "huge.png: cannot read it as an image");
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5)) << "it decoded rows first";

    // The plugin missing is not "the images differ" (1): it is 3.
    const unsigned char other[4] = {10, 20, 30, 255};
    write_rgba_png(dir + "/other.png", 16, 16, other);
    r = lltest::run({diff, dir + "/opaque.png", dir + "/other.png"}, ".",
                    {{"LIGHTLAB_OIIO_PLUGIN", "/nonexistent/liblightlab-oiio.so"}});
    EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
    expect_one_line(r, "lightlab-diff", "needs OpenImageIO");
}

TEST(Robust, MenuCallsOffscreen) {
    // GLUT's menu rules offscreen (menus kept, never opened): the answers
    // are freeglut 3.4's, line for line (measured with the same program
    // built against freeglut), and every call freeglut silently ignores is
    // one line on stderr saying why; the run itself succeeds.
    const std::string dir = lltest::fresh_dir("robust/menu-calls");
    auto r = lltest::run({lltest::bin("menu-calls"), "--backend", lltest::headless(), "--output", dir + "/m.png"}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "before any menu: 0\n"
                     "menus 1 2, current 2, data 42\n"
                     "after glutSetMenu(a): current 1, data none\n"
                     "after glutSetMenu(99): current 1\n"
                     "destroy callback: current menu 1\n"
                     "after glutDestroyMenu(a): current 0\n");
    const std::vector<std::string> warnings = {
        "menu-calls: glutAddMenuEntry: no current menu, so it does nothing (call glutCreateMenu or glutSetMenu "
        "first)",
        "menu-calls: glutAddSubMenu: there is no menu 77, so it does nothing",
        "menu-calls: glutChangeToMenuEntry: menu 2 has no entry 5 (it has 1; entries are numbered from 1), so it "
        "does nothing",
        "menu-calls: glutAttachMenu(7): not GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON, so it does "
        "nothing",
        "menu-calls: glutRemoveMenuItem: menu 1 has no entry 2 (it has 1; entries are numbered from 1), so it does "
        "nothing",
        "menu-calls: glutSetMenu: there is no menu 99, so it does nothing"};
    EXPECT_EQ(lltest::lines(r.err), warnings);
}

TEST(Robust, AbsurdCallsOnTheReference) {
    const std::string dir = lltest::fresh_dir("robust/absurd");
    struct Run {
        const char *program, *cases;  // CASE values, space-separated
        int exit_code;
    };
    // draw-arrays: first near INT_MAX with no array, 10^9 points with no
    // array (nothing to draw, nothing allocated), draws inside glBegin/glEnd
    // (case 3 reads past its own 3-element array: the reference wraps the
    // offset to where Mesa reads, 36 bytes before it, but no implementation
    // can make that read safe; left out). read-pixels: NULL, INT_MAX-wide and far-off rectangles
    // into buffers of the size GL asks for (cases 3, 4, 6 and 7 hand GL a
    // buffer smaller than w·h·4, the program's own fault, left out).
    // solids: zero and negative counts, a sponge too deep or with no offset.
    const Run runs[] = {{"absurd-draw-arrays", "1 2 4 5 6 7", 0},
                        {"absurd-read-pixels", "1 2 5 8 9 10", 0},
                        {"absurd-solids", "2 3 4 8 21 24", 0},
                        {"absurd-solids", "1 5 6 7 9 20", 1},
                        {"absurd-solids", "22 23", 1}};
    for (const Run &run : runs) {
        std::stringstream cases(run.cases);
        for (std::string c; cases >> c;) {
            SCOPED_TRACE(std::string(run.program) + " CASE=" + c);
            auto r = lltest::run({lltest::bin(run.program), "--backend", "reference", "--output", dir + "/a.png"}, dir,
                                 {{"CASE", c}}, 60);
            EXPECT_FALSE(r.timed_out);
            EXPECT_EQ(r.signal, 0) << r.err;
            EXPECT_EQ(r.exit_code, run.exit_code) << r.out << r.err;
            if (run.exit_code == 1 && c != "22" && c != "23")
                expect_one_line(r, run.program, "freeglut stops here (\"Failed to allocate memory in fgh");
            // A sponge of 11 levels (4^11 tetrahedra) and a NULL offset:
            // freeglut allocates 600 MB or dereferences NULL; lightlab stops.
            if (c == "22") expect_one_line(r, run.program, "glutSolidSierpinskiSponge: num_levels = 11 is more than");
            if (c == "23") expect_one_line(r, run.program, "glutWireSierpinskiSponge: offset is a null pointer");
        }
    }
}

}  // namespace
