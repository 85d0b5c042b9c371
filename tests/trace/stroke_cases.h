/*
 * The stroke-font calls freeglut-stroke-trace and lightlab-stroke-trace make,
 * one program each side: every character 0-255 of both fonts with its
 * width, the lengths of a two-line string, glutStrokeString with a
 * newline, and a string and characters with GLUT_STROKE_FONT_DRAW_JOIN_DOTS
 * on. What they send to GL (glBegin, glVertex2f, glEnd, glTranslatef)
 * is printed by the program's own GL functions, one line a call, floats as
 * exact hex; test_geometry compares the two.
 */
#include <stdio.h>

static void stroke_cases(void)
{
    void *fonts[2] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};
    const unsigned char two_lines[] = "Hello\nab", drawn[] = "ab\ncd";
    for (int f = 0; f < 2; f++) {
        printf("font %d height %a\n", f, glutStrokeHeight(fonts[f]));
        for (int c = 0; c < 256; c++) {
            printf("char %d width %d widthf %a\n", c, glutStrokeWidth(fonts[f], c), glutStrokeWidthf(fonts[f], c));
            glutStrokeCharacter(fonts[f], c);
        }
        printf("length %d %a\n", glutStrokeLength(fonts[f], two_lines), glutStrokeLengthf(fonts[f], two_lines));
        printf("string\n");
        glutStrokeString(fonts[f], drawn);
    }
    /* freeglut's join dots: each strip's points again, as points */
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 1);
    printf("join dots %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
    glutStrokeString(GLUT_STROKE_ROMAN, drawn); /* freeglut 3.4: no dots here */
    glutStrokeCharacter(GLUT_STROKE_ROMAN, 'A');
    glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, 'B');
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0);
    printf("join dots %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
    glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, 'x');
}

static void APIENTRY rec_stroke_Begin(GLenum m) { printf("Begin %d\n", m); }
static void APIENTRY rec_stroke_End(void) { printf("End\n"); }
static void APIENTRY rec_stroke_Vertex2f(GLfloat x, GLfloat y) { printf("Vertex2f %a %a\n", x, y); }
static void APIENTRY rec_stroke_Translatef(GLfloat x, GLfloat y, GLfloat z) { printf("Translatef %a %a %a\n", x, y, z); }
