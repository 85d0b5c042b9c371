// drawing.h: one cairo surface per format, and the write that leaves no
// partial file.
#include "drawing.h"

#include "base/errors.h"
#include "image/image.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cstdint>
#include <cstdio>

namespace ll {

void write_drawing(const std::string &path, double w, double h, const std::string &what,
                   const std::function<void(cairo_t *)> &draw) {
    const std::string ext = image_extension(path);
    const std::string tmp = path + ".tmp." + ext;
    cairo_surface_t *s = nullptr;
    if (ext == "svg") {
        s = cairo_svg_surface_create(tmp.c_str(), w, h);
    } else if (ext == "pdf") {
        s = cairo_pdf_surface_create(tmp.c_str(), w, h);
        // A fixed date: two runs, the same bytes.
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "1970-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, "1970-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "lightlab");
    } else if (ext == "png") {
        s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h));
    } else {
        throw Error(kUsageError, what + ": a drawing is .png, .svg or .pdf, not ." + ext);
    }
    cairo_t *cr = cairo_create(s);
    draw(cr);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) {
        if (ext == "png") {
            st = cairo_surface_write_to_png(s, tmp.c_str());
        } else {
            cairo_surface_finish(s);
            st = cairo_surface_status(s);
        }
    }
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(kRuntimeFailure, what + ": cannot write " + path + " (" + cairo_status_to_string(st) + ")");
    }
}

void paint_image(cairo_t *cr, const Image &image, double x, double y, double scale) {
    const int w = image.width, h = image.height;
    cairo_surface_t *pic = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(pic);
    unsigned char *data = cairo_image_surface_get_data(pic);
    const int stride = cairo_image_surface_get_stride(pic);
    for (int row = 0; row < h; row++)
        for (int col = 0; col < w; col++) {
            const unsigned char *p = &image.rgb[(static_cast<size_t>(row) * w + col) * 3];
            auto *q = reinterpret_cast<uint32_t *>(data + static_cast<size_t>(row) * stride) + col;
            *q = (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
        }
    cairo_surface_mark_dirty(pic);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, pic, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(pic);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x, y, w * scale, h * scale);
    cairo_stroke(cr);
}

}  // namespace ll
