// tool_args.h: one argv loop for the tools.
#include "tool_args.h"

#include "base/errors.h"
#include "base/options.h"

#include <cstdio>
#include <cstdlib>

namespace ll {

void parse_tool_args(int argc, char **argv, const char *usage, const std::vector<ToolOption> &options,
                     const std::function<void(const std::string &word)> &word) {
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        if (a == "--help") {
            std::fputs(usage, stdout);
            std::exit(0);
        }
        const ToolOption *option = nullptr;
        for (const ToolOption &o : options)
            if (o.name == a) option = &o;
        if (option) {
            if (i + 1 >= argc) throw Error(kUsageError, a + ": missing its value (see --help)");
            option->take(a, argv[++i]);
        } else if (word && a.rfind("--", 0) != 0) {
            word(a);
        } else {
            throw Error(kUsageError, a + ": unknown option (see --help)");
        }
    }
}

std::string tool_backend(const std::string &value) {
    if (value != "osmesa" && value != "egl" && value != "reference")
        throw Error(kUsageError, "--backend " + value + ": one of osmesa, egl, reference");
    return value;
}

void tool_size(const std::string &name, const std::string &value, int max, const std::string &example, int *w,
               int *h) {
    if (!parse_pair(value, 'x', 9, w, h) || *w < 1 || *h < 1 || *w > max || *h > max)
        throw Error(kUsageError, name + " " + value + ": not WxH with sizes from 1 to " + std::to_string(max) +
                                     " (e.g. " + example + ")");
}

}  // namespace ll
