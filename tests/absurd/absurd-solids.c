/*
 * freeglut's solids with zero and negative slices, stacks, sides and rings
 * (CASE=1..24: spheres, cones, tori, cylinders, sponges): freeglut 3.4
 * exits on negative slices, draws nothing on the rest; a sponge of 11
 * levels or with no offset is a sentence in lightlab.
 */
#include "probe.h"
void display(void) {
    clear_all();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    const char *which = getenv("CASE") ? getenv("CASE") : "1";
    printf("CASE=%s\n", which); fflush(stdout);
    int c = atoi(which);
    switch (c) {
    case 1: glutWireSphere(1, -5, 4); break;
    case 2: glutSolidSphere(1, 0, 0); break;
    case 3: glutSolidTorus(1, 2, -3, 0); break;
    case 4: glutSolidCone(1, 2, 8, -3); break;
    case 5: glutSolidSphere(1, -5, 4); break;
    case 6: glutSolidCone(1, 2, -8, 3); break;
    case 7: glutWireCone(1, 2, -8, 3); break;
    case 8: glutSolidTorus(0.2, 0.5, 4, -3); break;
    case 9: glutSolidSphere(1, -1, 2); break;
    case 10: glutWireSphere(1, -1, 2); break;
    case 11: glutSolidSphere(1, 300, 300); break;
    case 12: glutSolidCone(1, 2, -1, 1); break;
    case 13: glutWireTorus(0.2, 0.5, -4, 3); break;
    case 14: glutSolidSphere(0.5, 8, 1); break;
    case 15: glutSolidCone(0.5, 1, 8, 0); break;
    case 16: glutWireCone(0.5, 1, 0, 3); break;
    case 17: glutSolidSphere(0.5, INT_MIN, 3); break;
    case 18: glutSolidSphere(0.5, 70000, 2); break;
    case 19: glutSolidSphere(NAN, 8, 8); break;
    case 20: glutSolidCylinder(1, 2, -4, 2); break;
    case 21: glutWireCylinder(1, 2, 0, 2); break;
    case 22: glutSolidSierpinskiSponge(11, NULL, 1); break;
    case 23: glutWireSierpinskiSponge(1, NULL, 1); break;
    case 24: { double o[3] = {0, 0, 0}; glutSolidSierpinskiSponge(-7, o, 1); } break;
    }
    glDisable(GL_LIGHTING);
    summary("solid");
    glutSwapBuffers();
}
MAIN("f")
