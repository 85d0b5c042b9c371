/* The scene both hosts draw (tests/reference-alone): a lit, smooth-shaded
 * sphere of quad strips under a positional light with attenuation and a
 * specular highlight, depth-tested. GL(name) is how a host calls GL: gl##name
 * in the GLUT program, the reference's table in the program without one. */
static void scene(void) {
    const GLfloat light_position[] = {1.5f, 2.0f, 3.0f, 1.0f};
    const GLfloat light_diffuse[] = {1.0f, 0.9f, 0.8f, 1.0f};
    const GLfloat light_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat material_diffuse[] = {0.2f, 0.45f, 0.9f, 1.0f};
    const GLfloat material_specular[] = {0.8f, 0.8f, 0.8f, 1.0f};
    const int stacks = 24, slices = 32;
    int i, j;
    GL(ClearColor)(0.1f, 0.1f, 0.12f, 1.0f);
    GL(Clear)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GL(Enable)(GL_DEPTH_TEST);
    GL(ShadeModel)(GL_SMOOTH);
    GL(MatrixMode)(GL_PROJECTION);
    GL(LoadIdentity)();
    GL(Frustum)(-0.8, 0.8, -0.6, 0.6, 1.5, 10.0); /* 160x120: 4:3 */
    GL(MatrixMode)(GL_MODELVIEW);
    GL(LoadIdentity)();
    GL(Translatef)(0.0f, 0.0f, -4.0f);
    GL(Lightfv)(GL_LIGHT0, GL_POSITION, light_position);
    GL(Lightfv)(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    GL(Lightfv)(GL_LIGHT0, GL_SPECULAR, light_specular);
    GL(Lightf)(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    GL(Materialfv)(GL_FRONT, GL_DIFFUSE, material_diffuse);
    GL(Materialfv)(GL_FRONT, GL_SPECULAR, material_specular);
    GL(Materialf)(GL_FRONT, GL_SHININESS, 40.0f);
    GL(Enable)(GL_LIGHTING);
    GL(Enable)(GL_LIGHT0);
    for (i = 0; i < stacks; i++) {
        const float a0 = 3.14159265f * ((float)i / stacks - 0.5f), a1 = 3.14159265f * ((float)(i + 1) / stacks - 0.5f);
        GL(Begin)(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            const float b = 2.0f * 3.14159265f * (float)j / slices;
            const float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
            const float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
            GL(Normal3f)(x1, y1, z1);
            GL(Vertex3f)(x1, y1, z1);
            GL(Normal3f)(x0, y0, z0);
            GL(Vertex3f)(x0, y0, z0);
        }
        GL(End)();
    }
}
