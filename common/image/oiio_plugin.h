// The door between the runtime and OpenImageIO: liblightlab-oiio.so
// (oiio_plugin.cpp) exports one function, lightlab_oiio_api(), returning this
// table; the runtime opens the plugin with dlopen the first time it needs a
// format other than PNG or a comparison (image.cpp, oiio()). Plain C types
// and no exceptions cross it: each call returns 1 on success, or 0 with the
// reason in `why`.
#pragma once

#include "compare.h"

#include <cstddef>
#include <string>

extern "C" {

#define LIGHTLAB_OIIO_ABI 3

struct LightlabOiioApi {
    int abi;  // LIGHTLAB_OIIO_ABI of the plugin's build
    // sizeof(LightlabOiioApi) and sizeof(ll::CompareReport) as the plugin
    // was built: a layout change that forgot the ABI number still shows.
    size_t api_size, report_size;
    // The extensions OpenImageIO can write an 8-bit RGB image as, lower
    // case, without dots, separated by spaces ("avif bmp dpx exr ...").
    const char *(*writable_extensions)(void);
    // Encodes w x h RGB pixels (top row first) in memory, in the format named
    // by `format_path`'s extension: *bytes is malloc'd (the caller frees it).
    // `datetime` ("YYYY:MM:DD HH:MM:SS") is the date for formats that store
    // one. Returns -1 when that format's writer cannot write to memory
    // (libheif's, FITS): then write_rgb8.
    int (*encode_rgb8)(const char *format_path, int w, int h, const unsigned char *rgb, const char *datetime,
                       unsigned char **bytes, size_t *size, char *why, size_t why_size);
    // The same, written by OpenImageIO itself to the file `path`.
    int (*write_rgb8)(const char *path, const char *format_path, int w, int h, const unsigned char *rgb,
                      const char *datetime, char *why, size_t why_size);
    // An animation: `frames` w x h RGB images one after another in `rgb`,
    // written by OpenImageIO to the file `path` as the format of
    // `format_path` (one that holds several images: GIF), shown at `fps`
    // frames a second, looping.
    int (*write_frames_rgb8)(const char *path, const char *format_path, int w, int h, int frames,
                             const unsigned char *rgb, double fps, char *why, size_t why_size);
    // Reads `path` as 8-bit RGB: *rgb is malloc'd (the caller frees it).
    int (*read_rgb8)(const char *path, int *w, int *h, unsigned char **rgb, char *why, size_t why_size);
    // ImageBufAlgo::compare on two w x h RGB images: fills *report.
    int (*compare_rgb8)(const unsigned char *a, const unsigned char *b, int w, int h, int fail_lsb,
                        ll::CompareReport *report, char *why, size_t why_size);
};

const LightlabOiioApi *lightlab_oiio_api(void);
}

namespace ll {
// The runtime's side (image.cpp): the plugin's table, opened on first use;
// throws Error(kRuntimeFailure) "<what>: needs OpenImageIO ..." when the
// plugin can't be opened.
const LightlabOiioApi &oiio(const std::string &what);
}  // namespace ll
