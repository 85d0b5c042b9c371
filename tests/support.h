// Test plumbing: run a program as a user would, read the images it wrote.
#pragma once

#include "../common/image/image.h"

#include <map>
#include <string>
#include <vector>

namespace lltest {

struct Result {
    int exit_code = -1;     // the program's exit status
    int signal = 0;         // non-zero when it died of a signal (a crash)
    bool timed_out = false;
    std::string out, err;   // what it printed
};

// Runs argv[0] with argv in `cwd`; `env` entries set a variable, or unset it
// when the value is "<unset>". Stops it after `timeout_s` seconds.
Result run(const std::vector<std::string> &argv, const std::string &cwd = ".",
           const std::map<std::string, std::string> &env = {}, int timeout_s = 120);

// A fresh empty directory under the build tree's test-output/.
std::string fresh_dir(const std::string &name);
std::vector<std::string> list_dir(const std::string &dir);

// An 8-bit RGB image; fails the current test when it can't be read.
// (lightlab's own reader: PNG through libpng, other formats through the
// OpenImageIO plugin.)
ll::Image load(const std::string &path);
// The pixel at (x, y), top row 0.
void pixel(const ll::Image &img, int x, int y, int rgb[3]);

// A file's bytes ("" when it cannot be read).
std::string slurp(const std::string &path);

// The run did not crash and said one line on stderr, starting "<program>: "
// and holding `message` (a failure of the current test otherwise).
void expect_one_line(const Result &r, const std::string &program, const std::string &message);

// Lines of text, without the newline.
std::vector<std::string> lines(const std::string &text);

// The build's bin/ directory (set by CMake).
std::string bin(const std::string &program);

// The headless Mesa backends this build has, osmesa first: {"osmesa",
// "egl"}, or {"egl"} where Mesa has no OSMesa (25.1 and later). headless()
// is the first, the one a test that needs one Mesa render uses.
std::vector<std::string> mesa_backends();
std::string headless();
// `before`, then mesa_backends(), then `after`: {"reference"} gives
// {"reference", "osmesa", "egl"}, or {"reference", "egl"} without OSMesa.
std::vector<std::string> backends(const std::vector<std::string> &before, const std::vector<std::string> &after = {});

}  // namespace lltest
