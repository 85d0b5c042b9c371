// Errors as sentences, warnings and the program's name (errors.h).
#include "errors.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

namespace ll {

namespace {
std::string g_program = "lightlab";
bool g_leaving = false;
bool g_quiet = false;
}  // namespace

const std::string &program_name() { return g_program; }

void set_program_name(const char *argv0) {
    if (!argv0 || !*argv0) return;
    const char *slash = std::strrchr(argv0, '/');
    g_program = slash ? slash + 1 : argv0;
}

void leave(int status) {
    g_leaving = true;
    std::fflush(stdout);
    std::exit(status);
}

bool exiting_by_lightlab() { return g_leaving; }

void die(int code, const std::string &message) {
    std::fflush(stdout);
    std::fprintf(stderr, "%s: %s\n", g_program.c_str(), message.c_str());
    leave(code);
}

void guarded(const std::function<void()> &body) {
    try {
        body();
    } catch (const Error &e) {
        die(e.code, e.what());
    } catch (const std::bad_alloc &) {
        die(kRuntimeFailure, "out of memory (try a smaller --size)");
    } catch (const std::exception &e) {
        die(kRuntimeFailure, std::string("internal error: ") + e.what());
    }
}

void set_quiet(bool quiet) { g_quiet = quiet; }

void warning(const std::string &what) {
    if (g_quiet) return;
    std::fprintf(stderr, "%s: warning: %s\n", g_program.c_str(), what.c_str());
}

}  // namespace ll
