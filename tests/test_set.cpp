// --set changes the image exactly as the same change made in the source
// does. The cases are tests/set/cases.txt; the build
// made each changed program (set-<case>) from its source. Per case and
// backend: the program with --set and the changed program without it give
// the same pixels, every one, and not the pixels of the unchanged program
// (so no case compares a program with itself). No tolerance: --set makes
// the very GL calls the changed source makes, in the same GL state.
#include "support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

namespace {

struct Case {
    std::string name, program;
    std::vector<std::string> sets;
};

std::string trim(const std::string &s) {
    const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Case> read_cases() {
    std::ifstream in(LIGHTLAB_SET_CASES);
    std::vector<Case> cases;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::stringstream ss(line);
        for (std::string f; std::getline(ss, f, '|');) fields.push_back(trim(f));
        if (fields.size() != 5) {
            ADD_FAILURE() << LIGHTLAB_SET_CASES << ": not five fields: " << line;
            continue;
        }
        Case c{fields[0], fields[1], {}};
        std::stringstream sets(fields[2]);
        for (std::string s; sets >> s;) c.sets.push_back(s);
        cases.push_back(c);
    }
    return cases;
}

int pixels_differing(const ll::Image &a, const ll::Image &b) {
    if (a.width != b.width || a.height != b.height) return -1;
    int n = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3)
        n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
    return n;
}

TEST(Set, ChangesTheImageAsTheSameChangeInTheSource) {
    const std::vector<Case> cases = read_cases();
    ASSERT_GE(cases.size(), 10u) << "cases.txt lost its cases";
    const std::string dir = lltest::fresh_dir("set");
    for (const std::string &backend : lltest::backends({}, {"reference"})) {
        std::map<std::string, ll::Image> unchanged;
        for (const Case &c : cases) {
            SCOPED_TRACE(c.name + " on " + backend);
            const std::string stem = dir + "/" + c.name + "." + backend;
            if (!unchanged.count(c.program)) {
                const std::string out = dir + "/" + c.program + "." + backend + ".png";
                auto r = lltest::run({lltest::bin(c.program), "--backend", backend, "--output", out}, dir);
                ASSERT_EQ(r.exit_code, 0) << r.err;
                unchanged[c.program] = lltest::load(out);
            }
            std::vector<std::string> argv = {lltest::bin(c.program), "--backend", backend, "--output",
                                             stem + ".set.png"};
            for (const std::string &s : c.sets) {
                argv.push_back("--set");
                argv.push_back(s);
            }
            auto with_set = lltest::run(argv, dir);
            EXPECT_EQ(with_set.exit_code, 0) << with_set.err;
            EXPECT_EQ(with_set.err, "");
            auto changed = lltest::run(
                {lltest::bin("set-" + c.name), "--backend", backend, "--output", stem + ".source.png"}, dir);
            EXPECT_EQ(changed.exit_code, 0) << changed.err;
            EXPECT_EQ(changed.err, "");
            if (with_set.exit_code != 0 || changed.exit_code != 0) continue;
            const ll::Image a = lltest::load(stem + ".set.png"), b = lltest::load(stem + ".source.png");
            EXPECT_EQ(pixels_differing(a, b), 0) << "--set and the changed source differ: " << stem << ".set.png, "
                                                 << stem << ".source.png";
            EXPECT_GT(pixels_differing(a, unchanged[c.program]), 0)
                << "the change shows nowhere: the case tests nothing";
        }
    }
}

// The same --set given twice: the last one wins, as a second call in the
// source would.
TEST(Set, TheLastSetWins) {
    const std::string dir = lltest::fresh_dir("set-last");
    auto once = lltest::run({lltest::bin("spotlight"), "--backend", "reference", "--output", dir + "/once.png",
                             "--set", "light1.spot_cutoff=20"},
                            dir);
    auto twice = lltest::run({lltest::bin("spotlight"), "--backend", "reference", "--output", dir + "/twice.png",
                              "--set", "light1.spot_cutoff=60", "--set=GL_LIGHT1.GL_SPOT_CUTOFF=20"},
                             dir);
    ASSERT_EQ(once.exit_code, 0) << once.err;
    ASSERT_EQ(twice.exit_code, 0) << twice.err;
    EXPECT_EQ(pixels_differing(lltest::load(dir + "/once.png"), lltest::load(dir + "/twice.png")), 0);
}

}  // namespace
