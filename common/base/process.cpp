// Running another program and waiting for it, and writing a text file
// whole: what --compare, --explain, lightlab-sweep and lightlab-figures
// share.
#include "process.h"
#include "errors.h"

#include <cerrno>
#include <fcntl.h>
#include <cstdio>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace ll {

int run_and_wait(const std::string &path, const std::vector<std::string> &argv, const std::string &stdout_to) {
    std::vector<char *> args;
    for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    std::fflush(stdout);  // the child's output comes after ours
    pid_t pid = 0;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!stdout_to.empty())
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_to.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
    const int spawned =
        argv.empty() ? -1 : posix_spawn(&pid, path.c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string beside_this_program(const std::string &name) {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return name;
    self[n] = 0;
    const std::string path(self);
    return path.substr(0, path.rfind('/') + 1) + name;
}

void write_text_file(const std::string &path, const std::string &text, const std::string &what) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw Error(kRuntimeFailure, what + ": cannot write it");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, what + ": cannot rename it into place");
    }
}

std::string json_quoted(const std::string &s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
            continue;
        }
        out += c;
    }
    return out + "\"";
}

}  // namespace ll
