// ctest docs.sizes: the house's sizes (docs/ARCHITECTURE.md, "Sizes"): no
// source file over 600 lines but data, no function over 80 lines.
//   house_sizes SOURCE_DIR FILE...   (the files relative to SOURCE_DIR)
//
// A function is a brace block whose head (the text since the last ';', '{'
// or '}') ends in ')' (with const, noexcept, override or a trailing return
// type after it) and is not an if, for, while, switch or catch; lambdas and
// blocks inside it are its own lines. Comments, strings and character
// literals are blanked first, so their braces do not count. It is a
// reading of C and C++ good enough for this code, and says where it looked.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kMaxFileLines = 600;
constexpr int kMaxFunctionLines = 80;

// Data, not code: tables of numbers or of measured bounds, one entry a line.
const char *const kData[] = {"tests/conformance_expected.h", "common/glut/teaset_data.h", "common/glut/teapot_data.h"};

// `src` with comments, string and character literals (raw strings too)
// replaced by spaces, newlines kept.
std::string code_only(const std::string &src) {
    std::string out = src;
    size_t i = 0;
    auto blank = [&](size_t from, size_t to) {
        for (size_t k = from; k < to && k < out.size(); k++)
            if (out[k] != '\n') out[k] = ' ';
    };
    while (i < src.size()) {
        if (src.compare(i, 2, "//") == 0) {
            const size_t end = src.find('\n', i);
            blank(i, end == std::string::npos ? src.size() : end);
            i = end == std::string::npos ? src.size() : end;
        } else if (src.compare(i, 2, "/*") == 0) {
            const size_t end = src.find("*/", i + 2);
            const size_t stop = end == std::string::npos ? src.size() : end + 2;
            blank(i, stop);
            i = stop;
        } else if (src.compare(i, 2, "R\"") == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(src[i - 1])))) {
            const size_t open = src.find('(', i);
            const std::string delim = ")" + src.substr(i + 2, open - i - 2) + "\"";
            const size_t end = src.find(delim, open);
            const size_t stop = end == std::string::npos ? src.size() : end + delim.size();
            blank(i, stop);
            i = stop;
        } else if (src[i] == '"' || src[i] == '\'') {
            const char q = src[i];
            size_t k = i + 1;
            while (k < src.size() && src[k] != q && src[k] != '\n') k += src[k] == '\\' ? 2 : 1;
            blank(i, k + 1);
            i = k + 1;
        } else {
            i++;
        }
    }
    return out;
}

struct Block {
    bool function;
    int line;
};

bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
void trim_right(std::string &s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
}
// Whether `s` ends with the word `w` (not the end of a longer name).
bool ends_with_word(const std::string &s, const std::string &w) {
    return s.size() >= w.size() && s.compare(s.size() - w.size(), w.size(), w) == 0 &&
           (s.size() == w.size() || !identifier_char(s[s.size() - w.size() - 1]));
}
// A function's head: it ends in ')', perhaps followed by const, noexcept,
// override, final, mutable or a trailing return type.
bool signature_head(std::string h) {
    for (bool cut = true; cut;) {
        trim_right(h);
        cut = false;
        for (const char *w : {"const", "noexcept", "override", "final", "mutable"})
            if (ends_with_word(h, w)) {
                h.resize(h.size() - std::string(w).size());
                cut = true;
            }
        const size_t arrow = h.rfind("->"), paren = h.rfind(')');
        if (arrow != std::string::npos && (paren == std::string::npos || arrow > paren)) {
            h.resize(arrow);
            cut = true;
        }
    }
    return !h.empty() && h.back() == ')';
}
// A control statement's block: if, for, while, switch or catch (after an else).
bool control_head(const std::string &h) {
    size_t i = h.find_first_not_of(" \t\n");
    if (i == std::string::npos) return false;
    auto word_at = [&](size_t at) {
        size_t end = at;
        while (end < h.size() && identifier_char(h[end])) end++;
        return h.substr(at, end - at);
    };
    std::string w = word_at(i);
    if (w == "else") {
        i = h.find_first_not_of(" \t\n", i + 4);
        if (i == std::string::npos) return false;
        w = word_at(i);
    }
    return w == "if" || w == "for" || w == "while" || w == "switch" || w == "catch";
}

// Functions of more than kMaxFunctionLines lines: "FILE:LINE: N lines".
std::vector<std::string> long_functions(const std::string &path, const std::string &code) {
    std::vector<std::string> found;
    std::vector<Block> open;
    size_t statement = 0;  // where the current head starts
    int line = 1;
    for (size_t i = 0; i < code.size(); i++) {
        const char c = code[i];
        if (c == '\n') line++;
        if (c == ';') statement = i + 1;
        if (c == '{') {
            const std::string h = code.substr(statement, i - statement);
            const bool in_function = [&] {
                for (const Block &b : open)
                    if (b.function) return true;
                return false;
            }();
            const bool function = !in_function && signature_head(h) && !control_head(h);
            open.push_back({function, line});
            statement = i + 1;
        } else if (c == '}') {
            if (!open.empty()) {
                const Block b = open.back();
                open.pop_back();
                const int lines = line - b.line + 1;
                if (b.function && lines > kMaxFunctionLines)
                    found.push_back(path + ":" + std::to_string(b.line) + ": a function of " + std::to_string(lines) +
                                    " lines");
            }
            statement = i + 1;
        }
    }
    return found;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: house_sizes SOURCE_DIR FILE...\n");
        return 2;
    }
    int failures = 0, files = 0;
    for (int a = 2; a < argc; a++) {
        const std::string name = argv[a];
        std::ifstream in(std::string(argv[1]) + "/" + name, std::ios::binary);
        if (!in) {
            std::printf("FAIL: %s: cannot read it\n", name.c_str());
            failures++;
            continue;
        }
        std::stringstream s;
        s << in.rdbuf();
        const std::string src = s.str();
        files++;
        bool data = false;
        for (const char *d : kData) data = data || name == d;
        int lines = 0;
        for (char c : src) lines += c == '\n';
        if (lines > kMaxFileLines && !data) {
            std::printf("FAIL: %s: %d lines, more than %d (split it by what its parts do)\n", name.c_str(), lines,
                        kMaxFileLines);
            failures++;
        }
        if (data) continue;
        for (const std::string &f : long_functions(name, code_only(src))) {
            std::printf("FAIL: %s, more than %d (split it into named steps)\n", f.c_str(), kMaxFunctionLines);
            failures++;
        }
    }
    std::printf("%d files: %d over the house's sizes (files %d lines, functions %d)\n", files, failures,
                kMaxFileLines, kMaxFunctionLines);
    return failures ? 1 : 0;
}
