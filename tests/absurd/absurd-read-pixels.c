/*
 * glReadPixels with a NULL pointer, INT_MAX-wide and far-off rectangles
 * (CASE=1..10; 3, 4, 6 and 7 pass a buffer smaller than GL asks for).
 */
#define _GNU_SOURCE
#include "probe.h"
#include <sys/mman.h>
#include <unistd.h>
/* The extent a call wrote: a big MAP_NORESERVE mapping filled with 0xAB
 * (lazily, via page faults), then scan the resident pages. */
static void extent(const char *tag, unsigned char *buf, size_t size) {
    size_t pg = sysconf(_SC_PAGESIZE), npages = (size + pg - 1) / pg;
    unsigned char *vec = malloc(npages);
    mincore(buf, size, vec);
    size_t first = (size_t)-1, last = 0, resident = 0;
    for (size_t i = 0; i < npages; i++) if (vec[i] & 1) { resident++; if (first == (size_t)-1) first = i; last = i; }
    printf("%s: resident pages=%zu first=%zu last=%zu (byte range ~[%zu, %zu))\n", tag, resident, first, last,
           first * pg, (last + 1) * pg);
    /* within resident pages, find first/last byte != 0 (mapping is zero-filled; framebuffer is non-zero) */
    size_t fb = (size_t)-1, lb = 0, cnt = 0;
    for (size_t i = 0; i < npages; i++) if (vec[i] & 1)
        for (size_t b = i * pg; b < (i + 1) * pg && b < size; b++) if (buf[b]) { cnt++; if (fb == (size_t)-1) fb = b; lb = b; }
    printf("%s: nonzero bytes=%zu first=%zd last=%zd\n", tag, cnt, (ssize_t)fb, (ssize_t)lb);
    free(vec);
}
/* CASE=1: far-off and negative rectangles, negative sizes, NULL with 0x0 and 1x1. */
static void far_off_rectangles(void) {
    static unsigned char b[100 * 100 * 4];
    memset(b, 0xAB, sizeof b);
    if (!getenv("SKIP")) glReadPixels(INT_MAX - 10, INT_MAX - 10, 100, 100, GL_RGBA, GL_UNSIGNED_BYTE, b);
    int changed = 0; for (size_t i = 0; i < sizeof b; i++) changed += b[i] != 0xAB;
    printf("ReadPixels(INT_MAX-10,INT_MAX-10,100,100): err=0x%04X bytes changed=%d first px=%d,%d,%d,%d\n", glGetError(), changed, b[0], b[1], b[2], b[3]);
    memset(b, 0xAB, sizeof b);
    glReadPixels(-60, -60, 100, 100, GL_RGBA, GL_UNSIGNED_BYTE, b);
    changed = 0; for (size_t i = 0; i < sizeof b; i++) changed += b[i] != 0xAB;
    printf("ReadPixels(-60,-60,100,100): err=0x%04X bytes changed=%d px(60,60)=%d,%d,%d,%d px(0,0)=%d\n", glGetError(), changed,
           b[(60 * 100 + 60) * 4], b[(60 * 100 + 60) * 4 + 1], b[(60 * 100 + 60) * 4 + 2], b[(60 * 100 + 60) * 4 + 3], b[0]);
    memset(b, 0xAB, sizeof b);
    glReadPixels(INT_MIN + 10, INT_MIN + 10, 100, 100, GL_RGBA, GL_UNSIGNED_BYTE, b);
    changed = 0; for (size_t i = 0; i < sizeof b; i++) changed += b[i] != 0xAB;
    printf("ReadPixels(INT_MIN+10,INT_MIN+10,100,100): err=0x%04X bytes changed=%d\n", glGetError(), changed);
    glReadPixels(0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(0,0,-1,2): err=0x%04X\n", glGetError());
    glReadPixels(0, 0, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(0,0,2,-1): err=0x%04X\n", glGetError());
    glReadPixels(0, 0, INT_MIN, INT_MIN, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(0,0,INT_MIN,INT_MIN): err=0x%04X\n", glGetError());
    glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    printf("ReadPixels(0,0,0,0,NULL): err=0x%04X\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    printf("ReadPixels(0,0,1,1,NULL): err=0x%04X (survived)\n", glGetError());
    fflush(stdout);
}
/* CASE=2 and 3: w = INT_MAX, h = 2, bytes (2) or floats (3), and how far the call wrote. */
static void int_max_wide(const char *which) {
    /* w = INT_MAX, h = 2 into a NORESERVE mapping big enough for Mesa's stride */
    size_t size = (size_t)INT_MAX * 4 * 2 + (1u << 20);
    unsigned char *buf = mmap(NULL, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (buf == MAP_FAILED) { perror("mmap"); exit(1); }
    GLenum type = !strcmp(which, "2") ? GL_UNSIGNED_BYTE : GL_FLOAT;
    glReadPixels(0, 0, INT_MAX, 2, GL_RGBA, type, buf);
    printf("ReadPixels(0,0,INT_MAX,2,%s): err=0x%04X\n", type == GL_FLOAT ? "FLOAT" : "UBYTE", glGetError());
    extent("INT_MAX x 2", buf, size);
    fflush(stdout);
}
/* CASE=4: w = INT_MAX into a 512-byte buffer. */
static void int_max_small_buffer(void) {
    /* the brief's exact case: a small buffer */
    unsigned char *small = malloc(64 * 4 * 2);
    glReadPixels(0, 0, INT_MAX, 2, GL_RGBA, GL_UNSIGNED_BYTE, small);
    printf("ReadPixels(0,0,INT_MAX,2) into 512 bytes: err=0x%04X (survived)\n", glGetError());
    fflush(stdout);
}
/* CASE=6: w = INT_MAX into the middle of a 2048-byte block: the span written. */
static void int_max_into_block(void) {
    unsigned char *blk = malloc(2048);
    memset(blk, 0, 2048);
    glReadPixels(0, 0, INT_MAX, 2, GL_RGBA, GL_UNSIGNED_BYTE, blk + 1024);
    int lo = -1, hi = -1;
    for (int i = 0; i < 2048; i++) if (blk[i]) { if (lo < 0) lo = i; hi = i; }
    printf("ReadPixels(0,0,INT_MAX,2) into blk+1024: err=0x%04X written bytes span [%d, %d] relative to pixels\n", glGetError(), lo - 1024, hi - 1024);
}
/* CASE=7: w = 2^30 + 8 into a 1 MiB block: the span written. */
static void two_to_30_into_block(void) {
    unsigned char *blk = malloc(1 << 20);
    memset(blk, 0, 1 << 20);
    glReadPixels(0, 0, (1 << 30) + 8, 3, GL_RGBA, GL_UNSIGNED_BYTE, blk + 4096);
    int lo = -1, hi = -1;
    for (int i = 0; i < (1 << 20); i++) if (blk[i]) { if (lo < 0) lo = i; hi = i; }
    printf("ReadPixels(0,0,2^30+8,3) into blk+4096: err=0x%04X written bytes span [%d, %d] relative to pixels\n", glGetError(), lo - 4096, hi - 4096);
}
/* CASE=8: x near INT_MAX, one row. */
static void x_near_int_max(void) {
    static unsigned char b[100 * 100 * 4];
    glReadPixels(INT_MAX - 10, 0, 100, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(INT_MAX-10,0,100,1): err=0x%04X\n", glGetError());
}
/* CASE=9: y near INT_MAX, one column. */
static void y_near_int_max(void) {
    static unsigned char b[100 * 100 * 4];
    glReadPixels(0, INT_MAX - 10, 1, 100, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(0,INT_MAX-10,1,100): err=0x%04X\n", glGetError());
}
/* CASE=10: x and y near INT_MAX, a rectangle whose end does not overflow. */
static void both_near_int_max(void) {
    static unsigned char b[100 * 100 * 4];
    glReadPixels(INT_MAX - 10, INT_MAX - 10, 5, 5, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("ReadPixels(INT_MAX-10,INT_MAX-10,5,5) (no overflow): err=0x%04X\n", glGetError());
}
/* CASE=5: 3 rows of 40000 pixels: where the second row starts. */
static void rows_of_40000(void) {
    /* 3 rows of 40000 px: does Mesa's stride come from w=40000? */
    size_t size = (size_t)40000 * 4 * 3;
    unsigned char *buf = calloc(size, 1);
    glReadPixels(0, 0, 40000, 3, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    printf("ReadPixels(0,0,40000,3): err=0x%04X row0[0]=%d row1 at 160000: %d,%d,%d,%d row1 at 256: %d\n", glGetError(), buf[0],
           buf[160000], buf[160001], buf[160002], buf[160003], buf[256]);
    fflush(stdout);
    free(buf);
}
void display(void) {
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    tri();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    setvbuf(stdout, NULL, _IONBF, 0);
    const char *which = getenv("CASE") ? getenv("CASE") : "1";
    printf("CASE=%s\n", which);
    if (!strcmp(which, "1")) far_off_rectangles();
    else if (!strcmp(which, "2") || !strcmp(which, "3")) int_max_wide(which);
    else if (!strcmp(which, "4")) int_max_small_buffer();
    else if (!strcmp(which, "6")) int_max_into_block();
    else if (!strcmp(which, "7")) two_to_30_into_block();
    else if (!strcmp(which, "8")) x_near_int_max();
    else if (!strcmp(which, "9")) y_near_int_max();
    else if (!strcmp(which, "10")) both_near_int_max();
    else if (!strcmp(which, "5")) rows_of_40000();
    glutSwapBuffers();
}
MAIN("d")
