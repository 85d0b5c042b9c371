// gen-gl-entry-points GL_XML OUT [ENUMS_OUT]: writes OUT, the list of GL entry points a
// lightlab program may call, from the Khronos registry (gl.xml, Debian's
// khronos-api package): every command of GL 1.0 to 1.3, and the
// glWindowPos* of GL 1.4 (courses use them for text). One line each,
//   LL_GL(return type, name without "gl", (parameters), (arguments))
// in the registry's order, grouped by the version that added it. The build
// runs it (gl/CMakeLists.txt); gl_table.h expands OUT into the
// dispatch table, common/dispatch/dispatch.cpp into the exported gl* functions, the
// reference (reference/commands.h) into its commands, and every backend fills the
// table by name. Only what the registry says is read: <command> (<proto>,
// <param>) and <feature api="gl"> (<require><command name=...>).
//
// ENUMS_OUT, when given, names GL's enums for sentences (the reference's
// "glEnable(GL_FOG): not implemented", never "0x0B60"): every enum that a
// <feature api="gl"> from 1.0 to 3.2 requires, one line each,
//   LL_GL_ENUM(0x0B60, "GL_FOG")
// the first name in feature order kept where names share a value (0 is
// GL_FALSE and 0x0100 GL_DEPTH_BUFFER_BIT, not GL_POINTS or GL_ACCUM: the
// names suit the capabilities, modes and parameters the reference refuses,
// whose values are unique).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string &why) {
    std::fprintf(stderr, "gen-gl-entry-points: %s\n", why.c_str());
    std::exit(1);
}

// The text between the first `open` at or after `from` and the next `close`.
bool between(const std::string &s, const std::string &open, const std::string &close, size_t &from,
             std::string *out) {
    const size_t a = s.find(open, from);
    if (a == std::string::npos) return false;
    const size_t b = s.find(close, a + open.size());
    if (b == std::string::npos) return false;
    *out = s.substr(a + open.size(), b - a - open.size());
    from = b + close.size();
    return true;
}

// XML text with its tags taken out and its spaces made single.
std::string text(const std::string &xml) {
    std::string out;
    bool in_tag = false, space = false;
    for (char ch : xml) {
        if (ch == '<') in_tag = true;
        else if (ch == '>') in_tag = false;
        else if (!in_tag) {
            if (ch == ' ' || ch == '\n' || ch == '\t') {
                space = !out.empty();
            } else {
                if (space && out.back() != '*') out += ' ';
                space = false;
                out += ch;
            }
        }
    }
    return out;
}

struct Command {
    std::string ret, name, params, args;
};

// <proto>void <name>glAccum</name></proto>
// <param group="..."><ptype>GLenum</ptype> <name>op</name></param>
Command parse_command(const std::string &body) {
    Command c;
    size_t at = 0;
    std::string proto;
    if (!between(body, "<proto", "</proto>", at, &proto)) fail("a <command> without <proto>");
    proto = proto.substr(proto.find('>') + 1);
    size_t n = 0;
    if (!between(proto, "<name>", "</name>", n, &c.name)) fail("a <proto> without <name>");
    c.ret = text(proto.substr(0, proto.find("<name>")));
    std::string param;
    while (between(body, "<param", "</param>", at, &param)) {
        param = param.substr(param.find('>') + 1);
        std::string pname;
        size_t p = 0;
        if (!between(param, "<name>", "</name>", p, &pname)) fail(c.name + ": a <param> without <name>");
        c.params += (c.params.empty() ? "" : ", ") + text(param);
        c.args += (c.args.empty() ? "" : ", ") + pname;
    }
    if (c.params.empty()) c.params = "void";
    return c;
}

// Written whole or not at all: a failed run must not leave half a header.
void write_whole(const std::string &path, const std::string &content) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp);
        o << content;
        if (!o.flush()) fail(tmp + ": cannot write it");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path + ": cannot write it");
}

// The value of every <enum value="..." name="..."/> in the registry.
std::map<std::string, std::string> enum_values(const std::string &xml) {
    std::map<std::string, std::string> values;
    size_t at = 0;
    std::string attrs;
    while (between(xml, "<enum ", ">", at, &attrs)) {
        std::string value, name;
        size_t v = 0, n = 0;
        if (between(attrs, "value=\"", "\"", v, &value) && between(attrs, "name=\"", "\"", n, &name))
            values.emplace(name, value);
    }
    return values;
}

std::string enum_names(const std::string &xml, const std::string &source) {
    const std::map<std::string, std::string> values = enum_values(xml);
    const char *versions[] = {"1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1", "3_0", "3_1", "3_2"};
    std::ostringstream out;
    out << "/*\n * Generated by gen-gl-entry-points from " << source
        << " (do not edit: gl/gen_gl_entry_points.cpp says how).\n"
        << " * GL's enum names, GL 1.0 to 3.2, the first name of each value:\n"
        << " * LL_GL_ENUM(value, \"name\"); no include guard.\n */\n";
    std::set<unsigned long> seen;
    int count = 0;
    for (const char *v : versions) {
        std::string block;
        size_t f = 0;
        const std::string feature = std::string("GL_VERSION_") + v;
        if (!between(xml, "<feature api=\"gl\" name=\"" + feature + "\"", "</feature>", f, &block))
            fail(source + ": no " + feature);
        size_t r = 0;
        std::string name;
        while (between(block, "<enum name=\"", "\"", r, &name)) {
            const auto it = values.find(name);
            if (it == values.end()) fail(feature + " requires " + name + ", which has no value");
            const unsigned long value = std::strtoul(it->second.c_str(), nullptr, 0);
            if (value > 0xFFFFFFFFul || !seen.insert(value).second) continue;  // GL_ALL_ATTRIB_BITS & co. kept once
            out << "LL_GL_ENUM(" << it->second << ", \"" << name << "\")\n";
            count++;
        }
    }
    if (count < 500) fail(source + ": only " + std::to_string(count) + " GL enums found: not the GL registry");
    return out.str();
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: gen-gl-entry-points GL_XML OUT [ENUMS_OUT]\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) fail(std::string(argv[1]) + ": cannot read it (install the package khronos-api)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string xml = buffer.str();

    std::map<std::string, Command> commands;
    size_t at = 0;
    std::string body;
    while (between(xml, "<command>", "</command>", at, &body)) {
        Command c = parse_command(body);
        commands[c.name] = c;
    }
    if (commands.empty()) fail(std::string(argv[1]) + ": no <command> in it: not the GL registry");

    // The versions taken whole, then what GL 1.4 adds that courses use.
    const std::vector<std::pair<std::string, std::string>> features = {
        {"GL_VERSION_1_0", ""}, {"GL_VERSION_1_1", ""}, {"GL_VERSION_1_2", ""},
        {"GL_VERSION_1_3", ""}, {"GL_VERSION_1_4", "glWindowPos"}};
    std::ostringstream out;
    out << "/*\n * Generated by gen-gl-entry-points from " << argv[1]
        << " (do not edit: gl/gen_gl_entry_points.cpp says how).\n"
        << " * The one list of GL entry points lightlab programs may call: GL 1.0 to 1.3,\n"
        << " * and GL 1.4's glWindowPos*. LL_GL(return type, name without the gl prefix,\n"
        << " * (parameters), (arguments)); no include guard: it is included several times.\n */\n";
    std::set<std::string> written;
    for (const auto &[feature, prefix] : features) {
        std::string block;
        size_t f = 0;
        const std::string open = "<feature api=\"gl\" name=\"" + feature + "\"";
        if (!between(xml, open, "</feature>", f, &block)) fail(std::string(argv[1]) + ": no " + feature);
        out << "\n/* " << feature << (prefix.empty() ? "" : " (" + prefix + "*)") << " */\n";
        size_t r = 0;
        std::string name;
        int count = 0;
        while (between(block, "<command name=\"", "\"", r, &name)) {
            if (name.compare(0, prefix.size(), prefix) != 0 || written.count(name)) continue;
            const auto it = commands.find(name);
            if (it == commands.end()) fail(feature + " requires " + name + ", which has no <command>");
            const Command &c = it->second;
            out << "LL_GL(" << c.ret << ", " << c.name.substr(2) << ", (" << c.params << "), ("
                << c.args << "))\n";
            written.insert(name);
            count++;
        }
        if (count == 0) fail(feature + ": no commands taken from it");
    }
    write_whole(argv[2], out.str());
    if (argc == 4) write_whole(argv[3], enum_names(xml, argv[1]));
    return 0;
}
