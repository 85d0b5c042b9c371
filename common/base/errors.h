// Errors as sentences, warnings and the program's name: what every layer
// of the runtime reports through (docs/ARCHITECTURE.md, rule 5). C++17.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace ll {

// Every failure the user can cause is one sentence: "<program>: <what>: <why>".
// The runtime throws Error; the C entry points catch it, print it and exit
// with its code (2: the command line is wrong, 1: the machine can't do it).
enum ExitCode { kRuntimeFailure = 1, kUsageError = 2 };

struct Error : std::runtime_error {
    int code;
    Error(int exit_code, const std::string &message)
        : std::runtime_error(message), code(exit_code) {}
};

// The program's name as the user typed it, without directories.
const std::string &program_name();
void set_program_name(const char *argv0);

// Prints "<program>: <message>" on stderr and exits with `code`.
[[noreturn]] void die(int code, const std::string &message);

// Every exit lightlab itself decides (die, the end of an offscreen run, a
// closed window) goes through here: stdout is flushed, and exiting_by_lightlab()
// turns true, so that the atexit handler can tell it from a program's own
// exit() (glut/main.cpp).
[[noreturn]] void leave(int status);
bool exiting_by_lightlab();

// "<program>: warning: <what>" on stderr, unless set_quiet(true) (--quiet).
void warning(const std::string &what);
void set_quiet(bool quiet);
// Runs `body`; an Error or any other exception becomes die(). Every extern "C"
// entry point wraps its work in this, so no exception crosses into C code.
void guarded(const std::function<void()> &body);

}  // namespace ll
