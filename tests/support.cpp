#include "support.h"

#include <gtest/gtest.h>

#include "../common/backends/backend.h"
#include "../common/image/image.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#ifndef LIGHTLAB_BIN_DIR
#error "LIGHTLAB_BIN_DIR must be set by CMake"
#endif
#ifndef LIGHTLAB_TEST_OUTPUT
#error "LIGHTLAB_TEST_OUTPUT must be set by CMake"
#endif

namespace lltest {

std::string slurp(const std::string &path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::vector<std::string> mesa_backends() {
    std::vector<std::string> out;
    for (const std::string &b : ll::built_backends())
        if (b == "osmesa" || b == "egl") out.push_back(b);
    return out;
}

std::string headless() { return ll::default_mesa_backend(); }

std::vector<std::string> backends(const std::vector<std::string> &before, const std::vector<std::string> &after) {
    std::vector<std::string> out = before;
    for (const std::string &b : mesa_backends()) out.push_back(b);
    out.insert(out.end(), after.begin(), after.end());
    return out;
}

Result run(const std::vector<std::string> &argv, const std::string &cwd,
           const std::map<std::string, std::string> &env, int timeout_s) {
    // The reference copies the quirks of the Mesa on this machine, which
    // each reference run would ask Mesa for (a context, ~80 ms); asked once
    // here, LIGHTLAB_MESA_VERSION tells every program this test starts.
    static const bool asked = (ll::resolve_reference_target("mesa", true), true);
    (void)asked;
    Result r;
    static int counter = 0;
    const std::string base = std::string(LIGHTLAB_TEST_OUTPUT) + "/.run-" +
                             std::to_string(getpid()) + "-" + std::to_string(counter++);
    const std::string out_path = base + ".out", err_path = base + ".err";
    pid_t pid = fork();
    if (pid == 0) {
        int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int in = open("/dev/null", O_RDONLY);
        dup2(in, 0);
        dup2(o, 1);
        dup2(e, 2);
        if (chdir(cwd.c_str()) != 0) _exit(126);
        for (auto &kv : env) {
            if (kv.second == "<unset>")
                unsetenv(kv.first.c_str());
            else
                setenv(kv.first.c_str(), kv.second.c_str(), 1);
        }
        std::vector<char *> args;
        for (auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.out = slurp(out_path);
    r.err = slurp(err_path);
    unlink(out_path.c_str());
    unlink(err_path.c_str());
    return r;
}

std::string fresh_dir(const std::string &name) {
    const std::string dir = std::string(LIGHTLAB_TEST_OUTPUT) + "/" + name;
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    return dir;
}

std::vector<std::string> list_dir(const std::string &dir) {
    std::vector<std::string> names;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d)) {
            std::string n = e->d_name;
            if (n != "." && n != "..") names.push_back(n);
        }
        closedir(d);
    }
    return names;
}

ll::Image load(const std::string &path) {
    try {
        return ll::read_image(path);
    } catch (const std::exception &e) {
        ADD_FAILURE() << e.what();
        return {};
    }
}

void pixel(const ll::Image &img, int x, int y, int rgb[3]) {
    for (int c = 0; c < 3; c++) rgb[c] = -1;
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
        ADD_FAILURE() << "pixel (" << x << "," << y << ") is outside the " << img.width << "x" << img.height
                      << " image";
        return;
    }
    const size_t at = (static_cast<size_t>(y) * img.width + x) * 3;
    for (int c = 0; c < 3; c++) rgb[c] = img.rgb[at + c];
}

void expect_one_line(const Result &r, const std::string &program, const std::string &message) {
    EXPECT_EQ(r.signal, 0) << "crashed with signal " << r.signal;
    auto l = lines(r.err);
    ASSERT_EQ(l.size(), 1u) << "stderr must be one line, was:\n" << r.err;
    EXPECT_EQ(l[0].rfind(program + ": ", 0), 0u) << l[0];
    EXPECT_NE(l[0].find(message), std::string::npos) << "expected \"" << message << "\" in: " << l[0];
}

std::vector<std::string> lines(const std::string &text) {
    std::vector<std::string> v;
    std::stringstream s(text);
    std::string line;
    while (std::getline(s, line)) v.push_back(line);
    return v;
}

std::string bin(const std::string &program) { return std::string(LIGHTLAB_BIN_DIR) + "/" + program; }

}  // namespace lltest
