// Other processes and whole files: a program run and waited for, a file
// written whole under a temporary name, a string quoted for JSON.
#pragma once

#include <string>
#include <vector>

namespace ll {

// process.cpp: runs the program at `path` with argv (argv[0] its name, as
// it will say it) and waits; its exit status, or -1 when it could not start
// or died of a signal. `stdout_to`: a file its standard output goes to
// instead of ours (stderr stays ours, for its error sentences).
int run_and_wait(const std::string &path, const std::vector<std::string> &argv,
                 const std::string &stdout_to = "");
// The path of program `name` in the directory of the running program.
std::string beside_this_program(const std::string &name);
// Writes `text` to `path` whole (a temporary name, then renamed); `what`
// starts the sentence when it cannot.
void write_text_file(const std::string &path, const std::string &text, const std::string &what);
// `s` as a JSON string, quoted, with '"', '\\' and control characters escaped.
std::string json_quoted(const std::string &s);

}  // namespace ll
