/*
 * xshot [--crop X Y W H] OUT.png [X Y]...: the whole screen of $DISPLAY
 * (or the W x H rectangle at X, Y: a window) as a PNG, for tests that drive
 * a window (a menu has windows of its own, so reading the program's
 * framebuffer would not show it), and the colour of each screen pixel
 * (X, Y) asked for, one "X Y R G B" line each on stdout.
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    int cx = 0, cy = 0, cw = -1, ch = -1;
    if (argc >= 6 && strcmp(argv[1], "--crop") == 0) {
        cx = atoi(argv[2]), cy = atoi(argv[3]), cw = atoi(argv[4]), ch = atoi(argv[5]);
        argv += 5;
        argc -= 5;
    }
    if (argc < 2 || argc % 2 != 0) {
        fprintf(stderr, "usage: xshot [--crop X Y W H] OUT.png [X Y]...\n");
        return 2;
    }
    Display *d = XOpenDisplay(NULL);
    if (!d) {
        fprintf(stderr, "xshot: cannot open the display (is DISPLAY set?)\n");
        return 1;
    }
    Window root = DefaultRootWindow(d);
    XWindowAttributes a;
    XGetWindowAttributes(d, root, &a);
    XImage *img = XGetImage(d, root, 0, 0, (unsigned)a.width, (unsigned)a.height, AllPlanes, ZPixmap);
    if (!img) {
        fprintf(stderr, "xshot: cannot read the screen\n");
        return 1;
    }
    if (cw < 0) cw = a.width, ch = a.height;
    if (cx < 0 || cy < 0 || cw < 1 || ch < 1 || cx + cw > a.width || cy + ch > a.height) {
        fprintf(stderr, "xshot: --crop %d %d %d %d: not inside the %dx%d screen\n", cx, cy, cw, ch, a.width, a.height);
        return 2;
    }
    FILE *f = fopen(argv[1], "wb");
    if (!f) {
        fprintf(stderr, "xshot: %s: cannot write it\n", argv[1]);
        return 1;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)cw, (png_uint_32)ch, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    unsigned char *row = malloc((size_t)cw * 3);
    for (int y = 0; y < ch; y++) {
        for (int x = 0; x < cw; x++) {
            unsigned long p = XGetPixel(img, cx + x, cy + y);
            row[3 * x] = (unsigned char)((p & img->red_mask) >> 16);
            row[3 * x + 1] = (unsigned char)((p & img->green_mask) >> 8);
            row[3 * x + 2] = (unsigned char)(p & img->blue_mask);
        }
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    for (int i = 2; i + 1 < argc; i += 2) {
        const int x = atoi(argv[i]), y = atoi(argv[i + 1]);
        if (x < 0 || y < 0 || x >= a.width || y >= a.height) {
            printf("%d %d outside\n", x, y);
            continue;
        }
        unsigned long p = XGetPixel(img, x, y);
        printf("%d %d %lu %lu %lu\n", x, y, (p & img->red_mask) >> 16, (p & img->green_mask) >> 8, p & img->blue_mask);
    }
    png_destroy_write_struct(&png, &info);
    fclose(f);
    free(row);
    XDestroyImage(img);
    XCloseDisplay(d);
    return 0;
}
