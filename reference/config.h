// What a host sets for a reference context: which Mesa's departures from
// GL 2.1 it copies, how it shades, which pixel --explain follows, and where
// its failures and notes go. The runtime's reference backend
// (common/backends/reference.cpp) makes one from lightlab's options; any
// other host (a test, the browser's page) makes its own. Every field is the
// context's (Context::config): the reference keeps no process state of
// its own but the current context (GL's, context.h).
#pragma once

#include "quirks.h"

#include <functional>
#include <string>

namespace ll::ref {

struct Config {
    Target target;      // the quirks copied and the llvmpipe release followed (quirks.h)
    bool phong = false;  // --shading phong: lit, smooth, filled primitives lit per fragment
    // The pixel --explain follows (image coordinates, top row 0), or −1:
    // the context then keeps records of it (explain.h).
    int explain_x = -1, explain_y = -1;
    // A sentence the program cannot go on after ("glTexImage2D: not
    // implemented by the reference backend (...)"): the host says it and
    // ends the program; it must not return. Unset: the sentence on stderr,
    // exit status 1.
    std::function<void(const std::string &)> fail;
};

// Ends the program through the current context's Config::fail.
[[noreturn]] void fail(const std::string &sentence);

}  // namespace ll::ref
