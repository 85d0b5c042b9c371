// The tools' command lines (lightlab-figures, lightlab-sweep): options that
// take a value, --help, and the sentences their mistakes get, exit 2
// (docs/ARCHITECTURE.md, rule 5). Both tools read their arguments through
// parse_tool_args, so an option's mistake reads the same in each.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ll {

// An option that takes a value: `take(name, value)` reads it, and throws
// Error(kUsageError) with a sentence when the value is wrong.
struct ToolOption {
    std::string name;
    std::function<void(const std::string &name, const std::string &value)> take;
};

// Reads argv[1] to argv[argc - 1] in order: --help prints `usage` on
// stdout and exits 0; each of `options` takes the argument after it as
// its value ("NAME: missing its value (see --help)" when there is none);
// where `word` is given, an argument not starting with "--" goes to it (a
// program's name); anything else is "ARG: unknown option (see --help)".
void parse_tool_args(int argc, char **argv, const char *usage, const std::vector<ToolOption> &options,
                     const std::function<void(const std::string &word)> &word = nullptr);

// --backend's value, checked: osmesa, egl or reference.
std::string tool_backend(const std::string &value);

// Option `name`'s value as a size WxH, each side from 1 to `max`, into *w
// and *h; `example` is the sentence's example when it is not one.
void tool_size(const std::string &name, const std::string &value, int max, const std::string &example, int *w,
               int *h);

}  // namespace ll
