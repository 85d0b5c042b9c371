// test_conformance's checks (test_conformance.cpp says the form of the
// arguments) and what they share: the Mesa of this machine, the quirks the
// reference noted it copied.
#pragma once

#include "../reference/quirks.h"

#include <string>

// What one check is given: test_conformance CHECK [PROGRAM] [BACKEND-DRIVER].
struct CheckArgs {
    std::string program;         // "spotlight", "state-queries", ...
    std::string backend, driver; // "osmesa", "llvmpipe"
};

// The Mesa this machine has, as the reference looked it up ("25.0.7").
std::string mesa_here();
// What the reference copies for this Mesa (the measured release, "25.0").
ll::ref::Target this_target();
std::string this_release();
// Whether version ("25.0.7") is of one of the releases ("25.0", or several
// separated by spaces: "25.0 26.2").
bool same_release(const char *releases, const std::string &version);
// The quirks the reference noted it copied, "NAME §SECTION; ...", from its stderr.
std::string quirks_noted(const std::string &err);

// conformance_checks.cpp: each prints a line per case and "N passed, M
// failed", and returns the exit status.
int check_gl_errors(const CheckArgs &a);      // PROGRAM.expected and PROGRAM.reports on every backend
int check_same_output(const CheckArgs &a);    // Mesa's printed lines, the reference's, line for line
int check_quirk_output(const CheckArgs &a);   // the same, and --reference spec's differ just on quirk lines
int check_quirks_spec(const CheckArgs &a);    // --reference spec's image differs just in the quirks' panels
int check_readme_quirks(const CheckArgs &a);  // the README's quirk table is reference/quirks.cpp's
