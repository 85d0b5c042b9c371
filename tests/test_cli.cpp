// Bad input never crashes and never leaves a file behind: each case gets one
// line on stderr, "<program>: <what>: <why>", exit 2 for usage errors and 1
// for what the machine can't do, and the directory it ran in stays empty.
#include "support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace {

const std::string kDemo = "light-colors";

struct Case {
    const char *name;
    std::vector<std::string> args;
    std::map<std::string, std::string> env;
    int exit_code;
    const char *message;  // must appear in the one stderr line
};

void expect_one_clean_error(const Case &c, const std::string &dir) {
    std::vector<std::string> argv = {lltest::bin(kDemo)};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    // Where Mesa has no OSMesa (25.1 and later) a case about osmesa itself
    // cannot run, and says so; the others take egl, the headless backend there.
    const bool has_osmesa = lltest::headless() == "osmesa";
    if (!has_osmesa && std::string(c.name).find("osmesa") != std::string::npos)
        GTEST_SKIP() << c.name << ": this machine has no osmesa backend (Mesa 25.1 removed OSMesa)";
    for (std::string &a : argv)
        if (a == "osmesa" && !has_osmesa) a = lltest::headless();
    std::string message = c.message;  // "--compare osmesa: ..." says egl there
    for (const std::string opt : {"--backend ", "--compare "})
        for (size_t at = 0; !has_osmesa && (at = message.find(opt + "osmesa", at)) != std::string::npos; at++)
            message.replace(at + opt.size(), 6, lltest::headless());
    auto r = lltest::run(argv, dir, c.env, 60);
    SCOPED_TRACE(c.name);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, c.exit_code) << "stderr: " << r.err;
    lltest::expect_one_line(r, kDemo, message);
    EXPECT_TRUE(lltest::list_dir(dir).empty()) << "a file was left in " << dir;
}

class Cli : public ::testing::TestWithParam<Case> {};

TEST_P(Cli, OneLineExitCodeNoFile) {
    const std::string dir = lltest::fresh_dir(std::string("cli/") + GetParam().name);
    expect_one_clean_error(GetParam(), dir);
}

const std::map<std::string, std::string> kNoDisplay = {{"DISPLAY", "<unset>"}, {"WAYLAND_DISPLAY", "<unset>"}};

INSTANTIATE_TEST_SUITE_P(
    BadInput, Cli,
    ::testing::Values(
        Case{"unknown_option", {"--frobnicate"}, {}, 2, "--frobnicate: unknown option"},
        Case{"backend_missing_value", {"--backend"}, {}, 2, "--backend: missing its value"},
        Case{"size_missing_value", {"--backend", "osmesa", "--size"}, {}, 2, "--size: missing its value"},
        Case{"output_missing_value", {"--output"}, {}, 2, "--output: missing its value"},
        Case{"size_malformed", {"--backend", "osmesa", "--size", "big"}, {}, 2, "not of the form WxH"},
        Case{"size_half", {"--backend", "osmesa", "--size", "640x"}, {}, 2, "not of the form WxH"},
        Case{"size_zero", {"--backend", "osmesa", "--size", "0x480"}, {}, 2, "at least 1"},
        Case{"size_negative", {"--backend", "osmesa", "--size", "-640x480"}, {}, 2, "not of the form WxH"},
        Case{"size_oversized_osmesa", {"--backend", "osmesa", "--size", "100000x100000"}, {}, 2,
             "larger than the osmesa backend allows (at most 16384x16384)"},
        Case{"size_oversized_egl", {"--backend", "egl", "--size", "100000x100"}, {}, 2,
             "larger than the egl backend allows"},
        Case{"backend_unknown", {"--backend", "vulkan"}, {}, 2, "unknown backend (valid: osmesa, egl, glfw, reference)"},
        Case{"aspect_unknown", {"--backend", "osmesa", "--aspect", "crop"}, {}, 2,
             "--aspect crop: stretch (the window --size asks for, the default) or pad"},
        Case{"aspect_pad_explain", {"--backend", "reference", "--aspect", "pad", "--explain", "1,1"}, {}, 2,
             "--aspect pad: not with --explain"},
        Case{"aspect_pad_compare", {"--backend", "reference", "--aspect", "pad", "--compare", "osmesa"}, {}, 2,
             "--aspect pad: not with --compare"},
        Case{"aspect_pad_window", {"--backend", "glfw", "--aspect", "pad", "--size", "300x200"}, kNoDisplay, 2,
             "--aspect pad: for offscreen images"},
        Case{"osmesa_library_missing", {"--backend", "osmesa"},
             {{"LIGHTLAB_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8"}}, 1, "install libosmesa6"},
        Case{"egl_library_missing", {"--backend", "egl"},
             {{"LIGHTLAB_EGL_LIBRARY", "/nonexistent/libEGL.so.1"}}, 1, "install libegl1"},
        Case{"egl_no_such_device", {"--backend", "egl"}, {{"LIGHTLAB_EGL_DEVICE", "99"}}, 2,
             "no such EGL device"},
        Case{"glfw_no_display", {"--backend", "glfw"}, kNoDisplay, 1, "DISPLAY is not set"},
        Case{"glfw_dead_display", {"--backend", "glfw"}, {{"DISPLAY", ":4242"}}, 1, "does not answer"},
        Case{"output_dir_missing", {"--backend", "osmesa", "--output", "no/such/dir/x.png"}, {}, 1,
             "does not exist"},
        Case{"output_dir_is_a_file", {"--backend", "osmesa", "--output", "/etc/hostname/x.png"}, {}, 1,
             "is not a directory"},
        Case{"output_unwritable", {"--backend", "osmesa", "--output", "/proc/lightlab.png"}, {}, 1,
             "/proc/lightlab.png"},
        Case{"output_unknown_extension", {"--backend", "osmesa", "--output", "x.xyz"}, {}, 2,
             "unknown image extension '.xyz' (lightlab writes .png "},
        Case{"source_date_epoch_malformed", {"--backend", "reference", "--output", "x.tif"},
             {{"SOURCE_DATE_EPOCH", "yesterday"}}, 2, "SOURCE_DATE_EPOCH=yesterday: not a whole number of seconds"},
        Case{"oiio_plugin_missing", {"--backend", "reference", "--output", "x.tif"},
             {{"LIGHTLAB_OIIO_PLUGIN", "/nonexistent/liblightlab-oiio.so"}}, 1,
             "--output x.tif: needs OpenImageIO, which lightlab loads from liblightlab-oiio.so"},
        Case{"diff_dir_missing", {"--backend", "reference", "--compare", "osmesa", "--diff", "nosuch/d.png"}, {}, 1,
             "--diff nosuch/d.png: directory nosuch does not exist"},
        Case{"output_no_extension", {"--backend", "osmesa", "--output", "image"}, {}, 2,
             "no image extension"},
        // Mesa 22.3's OSMesaCreateContextExt crashes on a driver it lacks,
        // and EGL blames libegl-mesa0: lightlab refuses first.
        Case{"gallium_driver_unknown_osmesa", {"--backend", "osmesa"}, {{"GALLIUM_DRIVER", "bogus"}}, 2,
             "GALLIUM_DRIVER=bogus: not a Mesa driver lightlab can render with (llvmpipe or softpipe"},
        Case{"gallium_driver_zink_osmesa", {"--backend", "osmesa"}, {{"GALLIUM_DRIVER", "zink"}}, 2,
             "GALLIUM_DRIVER=zink: not a Mesa driver"},
        Case{"gallium_driver_unknown_egl", {"--backend", "egl"}, {{"GALLIUM_DRIVER", "swr"}}, 2,
             "GALLIUM_DRIVER=swr: not a Mesa driver"},
        Case{"egl_device_not_a_number", {"--backend", "egl"}, {{"LIGHTLAB_EGL_DEVICE", "abc"}}, 2,
             "LIGHTLAB_EGL_DEVICE=abc: not a device number"},
        Case{"egl_library_not_egl", {"--backend", "egl"}, {{"LIGHTLAB_EGL_LIBRARY", "libm.so.6"}}, 1,
             "--backend egl: libm.so.6 has no eglGetProcAddress"},
        Case{"frames_hexadecimal", {"--backend", "reference", "--frames", "0x10"}, {}, 2,
             "--frames 0x10: not a number"},
        Case{"reference_mode_unknown", {"--backend", "reference", "--reference", "gl3"}, {}, 2,
             "--reference gl3: mesa (copy the departures from GL 2.1 of the Mesa on this machine), mesa-22.3, mesa-25.0, "
             "mesa-26.2 (those of that release) or spec (follow GL 2.1)"},
        Case{"source_date_epoch_beyond_9999", {"--backend", "reference", "--output", "x.tif"},
             {{"SOURCE_DATE_EPOCH", "999999999999"}}, 2, "later than the year 9999"},
        Case{"fps_zero", {"--backend", "reference", "--fps", "0"}, {}, 2, "--fps 0: not a number from 1 to 1000"},
        Case{"output_bad_frame_number", {"--backend", "reference", "--output", "frame-%s.png"}, {}, 2,
             "--output frame-%s.png: a '%' starts the frame number, which is %d or %03d (write %% for a percent "
             "sign)"},
        Case{"output_two_frame_numbers", {"--backend", "reference", "--output", "%d-%d.png"}, {}, 2,
             "--output %d-%d.png: two frame numbers"},
        Case{"compare_frames", {"--backend", "reference", "--compare", "osmesa", "--frames", "3"}, {}, 2,
             "--compare osmesa: compares one frame (leave out --frames and the frame number of --output)"},
        Case{"explain_malformed", {"--backend", "reference", "--explain", "450"}, {}, 2,
             "--explain 450: not X,Y in image coordinates (whole numbers, the top row is 0; e.g. --explain 450,609)"},
        Case{"explain_outside", {"--backend", "reference", "--explain", "900,0"}, {}, 2,
             "--explain 900,0: outside the 900x900 image (x from 0 to 899, y from 0 to 899, the top row 0)"},
        Case{"explain_json_alone", {"--backend", "reference", "--explain-json", "e.json"}, {}, 2,
             "--explain-json e.json: only with --explain X,Y"},
        Case{"shading_unknown", {"--backend", "reference", "--shading", "blinn"}, {}, 2,
             "--shading blinn: gouraud (GL's, the default) or phong"},
        // --shading phong on Mesa: a fragment shader of one's own that does
        // not build is one sentence with the compiler's log, exit 1.
        Case{"phong_shader_does_not_compile", {"--backend", "osmesa", "--shading", "phong"},
             {{"LIGHTLAB_PHONG_FRAGMENT_SHADER", LIGHTLAB_TEST_SOURCE_DIR "/phong/broken.frag"}}, 1,
             "--shading phong: the fragment shader " LIGHTLAB_TEST_SOURCE_DIR "/phong/broken.frag does not compile: "
             "0:5(18): error: `undeclared_variable' undeclared; 0:6(2): error: value of type vec3 cannot be "
             "assigned to variable of type vec4"},
        Case{"phong_shader_does_not_compile_egl", {"--backend", "egl", "--shading", "phong"},
             {{"LIGHTLAB_PHONG_FRAGMENT_SHADER", LIGHTLAB_TEST_SOURCE_DIR "/phong/broken.frag"}}, 1,
             "does not compile: 0:5(18): error: `undeclared_variable' undeclared; 0:6(2)"},
        Case{"phong_shader_uniform_type", {"--backend", "osmesa", "--shading", "phong"},
             {{"LIGHTLAB_PHONG_FRAGMENT_SHADER", LIGHTLAB_TEST_SOURCE_DIR "/phong/wrong-type.frag"}}, 1,
             "--shading phong: the GLSL program's uniform ll_fog_exp_scale does not take lightlab's value (declare "
             "it float)"},
        Case{"phong_shader_missing", {"--backend", "osmesa", "--shading", "phong"},
             {{"LIGHTLAB_PHONG_FRAGMENT_SHADER", "/nonexistent/phong.frag"}}, 1,
             "LIGHTLAB_PHONG_FRAGMENT_SHADER=/nonexistent/phong.frag: cannot read it (unset it for lightlab's own "
             "fragment shader)"},
        // --set: each kind of mistake names what is valid.
        Case{"set_missing_value", {"--backend", "reference", "--set"}, {}, 2, "--set: missing its value"},
        Case{"set_not_name_value", {"--backend", "reference", "--set", "light1"}, {}, 2,
             "--set light1: not of the form NAME=VALUE (e.g. --set GL_LIGHT1.GL_SPOT_CUTOFF=30)"},
        Case{"set_unknown_name", {"--backend", "reference", "--set", "brightness=1"}, {}, 2,
             "--set brightness=1: unknown name brightness (valid: GL_LIGHTn.<parameter>, GL_FRONT.<parameter>"},
        Case{"set_unknown_light_parameter", {"--backend", "reference", "--set", "light1.spot_cutof=30"}, {}, 2,
             "--set light1.spot_cutof=30: GL_LIGHT1 has no parameter GL_SPOT_CUTOF (valid: GL_AMBIENT, GL_DIFFUSE, "
             "GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, "
             "GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION)"},
        Case{"set_unknown_material_parameter", {"--backend", "reference", "--set", "GL_FRONT.GL_SPOT_CUTOFF=3"}, {},
             2, "GL_FRONT has no parameter GL_SPOT_CUTOFF (valid: GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, "
                "GL_SHININESS, GL_AMBIENT_AND_DIFFUSE)"},
        Case{"set_no_such_light", {"--backend", "reference", "--set", "GL_LIGHT8=on"}, {}, 2,
             "--set GL_LIGHT8=on: GL_LIGHT8: there are 8 lights, GL_LIGHT0 to GL_LIGHT7"},
        Case{"set_not_a_face", {"--backend", "reference", "--set", "GL_SIDE.GL_SHININESS=3"}, {}, 2,
             "GL_SIDE is neither a light (GL_LIGHT0..7) nor a face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)"},
        Case{"set_shininess_range", {"--backend", "reference", "--set", "GL_FRONT.GL_SHININESS=200"}, {}, 2,
             "--set GL_FRONT.GL_SHININESS=200: GL_SHININESS (n_s) must be from 0 to 128"},
        Case{"set_cutoff_range", {"--backend", "reference", "--set", "light0.spot_cutoff=91"}, {}, 2,
             "GL_SPOT_CUTOFF (θ_l) must be from 0 to 90, or 180"},
        Case{"set_attenuation_negative", {"--backend", "reference", "--set", "light0.quadratic_attenuation=-1"}, {},
             2, "GL_QUADRATIC_ATTENUATION (a_2) must be at least 0"},
        Case{"set_colour_count", {"--backend", "reference", "--set", "light0.diffuse=1,0"}, {}, 2,
             "GL_DIFFUSE takes 4 numbers r,g,b,a (or 3, with a = 1; or 1, a grey), not 2"},
        Case{"set_position_w", {"--backend", "reference", "--set", "light0.position=1,2,3"}, {}, 2,
             "GL_POSITION takes 4 numbers x,y,z,w (w = 1: a point light at x,y,z; w = 0: a directional light"},
        Case{"set_not_a_number", {"--backend", "reference", "--set", "light0.diffuse=1,x,0"}, {}, 2,
             "'x' is not a number (write decimals: 0.5, 30, 1e-3)"},
        Case{"set_infinite", {"--backend", "reference", "--set", "light0.diffuse=1e39,0,0"}, {}, 2,
             "'1e39' is too large for GL"},
        Case{"set_shade_model", {"--backend", "reference", "--set", "shade_model=phong"}, {}, 2,
             "GL_SHADE_MODEL is GL_FLAT or GL_SMOOTH"},
        Case{"set_capability", {"--backend", "reference", "--set", "lighting=maybe"}, {}, 2,
             "GL_LIGHTING is on or off (or 1, 0)"},
        Case{"set_two_dots", {"--backend", "reference", "--set", "a.b.c=1"}, {}, 2,
             "a name is one GL name (GL_SHADE_MODEL) or two joined by a dot"},
        Case{"output_name_too_long", {"--backend", "reference", "--output", std::string(252, 'n') + ".png"}, {}, 2,
             "the file name is 256 bytes long; the directory takes at most 255"}),
    [](const ::testing::TestParamInfo<Case> &i) { return std::string(i.param.name); });

TEST(CliReference, RefusesAGlCallItLacksByName) {
    // Every GL 1.0-1.3 entry links; one the reference does not implement
    // runs on Mesa and stops the reference with one line naming it, no image.
    const std::string dir = lltest::fresh_dir("cli/refuses-by-name");
    auto mesa = lltest::run({lltest::bin("uses-glTexImage2D"), "--backend", lltest::headless(), "--output", dir + "/m.png"});
    EXPECT_EQ(mesa.exit_code, 0) << mesa.err;
    auto ref = lltest::run({lltest::bin("uses-glTexImage2D"), "--backend", "reference", "--output", dir + "/r.png"});
    EXPECT_EQ(ref.exit_code, 1);
    EXPECT_EQ(ref.err,
              "uses-glTexImage2D: glTexImage2D: not implemented by the reference backend (use --backend osmesa or "
              "egl)\n");
    EXPECT_EQ(lltest::list_dir(dir), std::vector<std::string>{"m.png"});
}

TEST(CliReference, RefusesACapabilityByItsGlName) {
    // glEnable(GL_LINE_STIPPLE) draws on Mesa; the reference names the call
    // and the capability by the name the registry gives its value, not 0x0B24.
    const std::string dir = lltest::fresh_dir("cli/refuses-line-stipple");
    auto mesa = lltest::run({lltest::bin("uses-line-stipple"), "--backend", lltest::headless(), "--output", dir + "/m.png"});
    EXPECT_EQ(mesa.exit_code, 0) << mesa.err;
    auto ref = lltest::run({lltest::bin("uses-line-stipple"), "--backend", "reference", "--output", dir + "/r.png"});
    EXPECT_EQ(ref.exit_code, 1);
    EXPECT_EQ(ref.err, "uses-line-stipple: glEnable(GL_LINE_STIPPLE): not implemented by the reference backend (use "
                       "--backend osmesa or egl)\n");
    EXPECT_EQ(lltest::list_dir(dir), std::vector<std::string>{"m.png"});
}

TEST(CliHelp, PrintsUsageAndExitsZero) {
    auto r = lltest::run({lltest::bin(kDemo), "--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("usage: " + kDemo), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--backend"), std::string::npos);
    EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CliOutput, OffscreenDefaultIsProgramNameDotPng) {
    const std::string dir = lltest::fresh_dir("cli/default-output");
    auto r = lltest::run({lltest::bin(kDemo), "--backend", lltest::headless()}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(lltest::list_dir(dir), std::vector<std::string>{kDemo + ".png"});
}

TEST(CliOutput, FormatsByExtension) {
    // .png .tif .exr .jpg at least, each readable back at the right size.
    const std::string dir = lltest::fresh_dir("cli/formats");
    for (const std::string ext : {"png", "tif", "exr", "jpg"}) {
        const std::string f = dir + "/out." + ext;
        auto r = lltest::run({lltest::bin(kDemo), "--backend", lltest::headless(), "--size", "64x48", "--output", f});
        EXPECT_EQ(r.exit_code, 0) << ext << ": " << r.err;
        auto img = lltest::load(f);
        EXPECT_EQ(img.width, 64) << ext;
        EXPECT_EQ(img.height, 48) << ext;
    }
    EXPECT_EQ(lltest::list_dir(dir).size(), 4u) << "no temporary files may remain";
}

// --aspect pad at 16:9: the program renders its square (the smaller side)
// and the image is padded with its clear colour, the square in the middle;
// the square is, pixel for pixel, the program's square render; one line on
// stderr says so (none under --quiet). stretch, the default, gives the
// program the wide window, as a window would (the sphere an ellipse: the
// image differs from the padded one).
TEST(CliOutput, AspectPadRendersTheSquareAndPadsIt) {
    const std::string dir = lltest::fresh_dir("cli/aspect");
    for (const std::string &backend : {lltest::headless(), std::string("reference")}) {
        SCOPED_TRACE(backend);
        auto pad = lltest::run({lltest::bin(kDemo), "--backend", backend, "--size", "320x180", "--aspect", "pad",
                                "--output", dir + "/pad.png"});
        ASSERT_EQ(pad.exit_code, 0) << pad.err;
        lltest::expect_one_line(pad, kDemo, "--aspect pad: rendered 180x180, the program's square, and padded to "
                                            "320x180 with its clear colour");
        auto square = lltest::run({lltest::bin(kDemo), "--backend", backend, "--size", "180x180", "--output",
                                   dir + "/square.png"});
        ASSERT_EQ(square.exit_code, 0) << square.err;
        auto quiet = lltest::run({lltest::bin(kDemo), "--backend", backend, "--size", "320x180", "--aspect", "pad",
                                  "--quiet", "--output", dir + "/quiet.png"});
        EXPECT_TRUE(quiet.err.empty()) << quiet.err;
        auto wide = lltest::run({lltest::bin(kDemo), "--backend", backend, "--size", "320x180", "--output",
                                 dir + "/wide.png"});
        ASSERT_EQ(wide.exit_code, 0) << wide.err;
        const ll::Image p = lltest::load(dir + "/pad.png"), s = lltest::load(dir + "/square.png");
        ASSERT_EQ(p.width, 320);
        ASSERT_EQ(p.height, 180);
        int clear[3];
        lltest::pixel(s, 0, 0, clear);  // the demo's corner is its clear colour
        long long middle_differs = 0, pad_differs = 0;
        for (int y = 0; y < 180; y++)
            for (int x = 0; x < 320; x++) {
                int a[3], b[3];
                lltest::pixel(p, x, y, a);
                const bool inside = x >= 70 && x < 250;
                if (inside) lltest::pixel(s, x - 70, y, b);
                else std::copy(clear, clear + 3, b);
                (inside ? middle_differs : pad_differs) += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
            }
        EXPECT_EQ(middle_differs, 0) << "the middle is not the square render";
        EXPECT_EQ(pad_differs, 0) << "the padding is not the clear colour";
        EXPECT_EQ(lltest::load(dir + "/quiet.png").rgb, p.rgb);
        EXPECT_NE(lltest::load(dir + "/wide.png").rgb, p.rgb) << "stretch gave the padded image";
    }
}

TEST(CliOutput, FailedRunKeepsThePreviousImage) {
    // A failure must not leave a partial or stale file: an existing image
    // survives a run that fails before writing.
    const std::string dir = lltest::fresh_dir("cli/keep");
    const std::string f = dir + "/keep.png";
    { std::ofstream(f) << "previous"; }
    auto r = lltest::run({lltest::bin(kDemo), "--backend", lltest::headless(), "--size", "0x0", "--output", f});
    EXPECT_EQ(r.exit_code, 2);
    std::ifstream in(f);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "previous");
}

TEST(CliInfo, PrintsBackendAndGlStrings) {
    const std::string dir = lltest::fresh_dir("cli/info");
    auto r = lltest::run({lltest::bin(kDemo), "--backend", lltest::headless(), "--info", "--output", dir + "/i.png"});
    EXPECT_EQ(r.exit_code, 0);
    for (const std::string &s : {"backend: " + lltest::headless(), std::string("GL_VENDOR: "),
                                 std::string("GL_RENDERER: "), std::string("GL_VERSION: "),
                                 std::string("quirks: the reference copies mesa-")})
        EXPECT_NE(r.err.find(s), std::string::npos) << s << " missing from:\n" << r.err;
    // The reference names the quirk set it copies, and the release is the
    // one Mesa's GL_VERSION names (a measured one, or the newest measured).
    auto ref = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--info", "--output", dir + "/r.png"});
    EXPECT_EQ(ref.exit_code, 0) << ref.err;
    EXPECT_NE(ref.err.find("quirks: mesa-"), std::string::npos) << ref.err;
    // Asked of Mesa itself (ci/test names the version for the whole suite,
    // in LIGHTLAB_MESA_VERSION): the same set as the Mesa backend's --info.
    auto asked = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--info", "--output", dir + "/a.png"},
                             dir, {{"LIGHTLAB_MESA_VERSION", "<unset>"}});
    EXPECT_EQ(asked.exit_code, 0) << asked.err;
    const std::string copies = "quirks: the reference copies ";
    const size_t from = r.err.find(copies) + copies.size();  // the line is there (checked above)
    const std::string set = r.err.substr(from, r.err.find_first_of(" \n", from) - from);  // "mesa-22.3"
    EXPECT_EQ(set.rfind("mesa-", 0), 0u) << set;
    EXPECT_NE(asked.err.find("quirks: " + set + " (--reference mesa)"), std::string::npos) << set << " not in:\n" << asked.err;
    auto named = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--reference", "mesa-25.0", "--info",
                              "--output", dir + "/n.png"});
    EXPECT_NE(named.err.find("quirks: mesa-25.0 (--reference mesa-25.0)"), std::string::npos) << named.err;
    // A Mesa the table has not measured: the newest measured release, said once.
    auto unknown = lltest::run({lltest::bin(kDemo), "--backend", "reference", "--info", "--output", dir + "/u.png"},
                               dir, {{"LIGHTLAB_MESA_VERSION", "24.2.1"}});
    EXPECT_NE(unknown.err.find("quirks: mesa-26.2"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("note: the quirk table has not measured Mesa 24.2.1; the reference follows the newest "
                               "Mesa it was measured against, 26.2"),
              std::string::npos)
        << unknown.err;
}

}  // namespace
