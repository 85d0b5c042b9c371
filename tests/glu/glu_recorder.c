#include "glu_recorder.h"

#include <stdio.h>

static int g_recording;

void grec_case(const char *shape, GLenum style, GLenum normals, GLenum orientation, GLboolean texture)
{
    printf("case %s style %u normals %u orientation %u texture %d\n", shape, style, normals, orientation, texture);
    g_recording = 1;
}

void grec_end(void)
{
    printf("end\n");
    g_recording = 0;
    fflush(stdout);
}

void APIENTRY grec_Begin(GLenum mode) { if (g_recording) printf("Begin %u\n", mode); }
void APIENTRY grec_End(void) { if (g_recording) printf("End\n"); }
void APIENTRY grec_Vertex2f(GLfloat x, GLfloat y) { if (g_recording) printf("Vertex2f %a %a\n", x, y); }
void APIENTRY grec_Vertex3f(GLfloat x, GLfloat y, GLfloat z)
{
    if (g_recording) printf("Vertex3f %a %a %a\n", x, y, z);
}
void APIENTRY grec_Normal3f(GLfloat x, GLfloat y, GLfloat z)
{
    if (g_recording) printf("Normal3f %a %a %a\n", x, y, z);
}
void APIENTRY grec_TexCoord2f(GLfloat s, GLfloat t) { if (g_recording) printf("TexCoord2f %a %a\n", s, t); }
void APIENTRY grec_Translatef(GLfloat x, GLfloat y, GLfloat z)
{
    if (g_recording) printf("Translatef %a %a %a\n", x, y, z);
}
void APIENTRY grec_Scalef(GLfloat x, GLfloat y, GLfloat z)
{
    if (g_recording) printf("Scalef %a %a %a\n", x, y, z);
}
