// The glut*Func calls: the callbacks GLUT's loop and the window backend
// call (freeglut's fg_callbacks.c).
#include "glut_state.h"

using namespace ll;

extern "C" {

void glutDisplayFunc(void (*func)(void)) { g.callbacks.display = func; }
void glutReshapeFunc(void (*func)(int, int)) { g.callbacks.reshape = func; }
void glutKeyboardFunc(void (*func)(unsigned char, int, int)) { g.callbacks.keyboard = func; }
void glutSpecialFunc(void (*func)(int, int, int)) { g.callbacks.special = func; }
void glutMouseFunc(void (*func)(int, int, int, int)) { g.callbacks.mouse = func; }
void glutMotionFunc(void (*func)(int, int)) { g.callbacks.motion = func; }
void glutIdleFunc(void (*func)(void)) { g.callbacks.idle = func; }

void glutKeyboardUpFunc(void (*func)(unsigned char, int, int)) { g.callbacks.keyboard_up = func; }
void glutSpecialUpFunc(void (*func)(int, int, int)) { g.callbacks.special_up = func; }
void glutPassiveMotionFunc(void (*func)(int, int)) { g.callbacks.passive_motion = func; }
void glutEntryFunc(void (*func)(int)) { g.callbacks.entry = func; }
void glutVisibilityFunc(void (*func)(int)) { g.callbacks.visibility = func; }
void glutCloseFunc(void (*func)(void)) { g.callbacks.close = func; }
void glutWMCloseFunc(void (*func)(void)) { g.callbacks.close = func; }
void glutMouseWheelFunc(void (*func)(int, int, int, int)) { g.callbacks.mouse_wheel = func; }
void glutIgnoreKeyRepeat(int ignore) { g.callbacks.ignore_key_repeat = ignore != 0; }
void glutSetKeyRepeat(int) {}  // freeglut: the X server's global setting; lightlab leaves it alone

}  // extern "C"
