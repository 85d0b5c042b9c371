/*
 * Saves a freeglut program's first frame and ends it: the back buffer is
 * read before the swap (the front buffer of a single-buffered program), written as binary PPM (top row first) to the file
 * named by LIGHTLAB_CAPTURE, and the program exits 0.
 * It ends with _exit, not exit: the frame is saved, and exit's handlers
 * (freeglut destroying its window, then Mesa 25's GLX presenting the front
 * buffer of a single-buffered context into that window) end in an X error
 * and exit status 1 (BadDrawable in X_ShmPutImage, measured on Debian 13).
 */
#include <GL/freeglut.h>

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

void lightlab_freeglut_capture(void)
{
    const char *path = getenv("LIGHTLAB_CAPTURE");
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *pixels = malloc((size_t)w * h * 3);
    FILE *f;
    int y;
    if (!path || !pixels) {
        fprintf(stderr, "freeglut capture: set LIGHTLAB_CAPTURE to the output .ppm\n");
        exit(1);
    }
    glFinish();
    glReadBuffer(glutGet(GLUT_WINDOW_DOUBLEBUFFER) ? GL_BACK : GL_FRONT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--) fwrite(pixels + (size_t)y * w * 3, 1, (size_t)w * 3, f);
    if (fclose(f) != 0) {
        perror(path);
        exit(1);
    }
    free(pixels);
    fflush(NULL);
    _exit(0);
}
