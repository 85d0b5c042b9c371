/*
 * lightlab/glut.h — the one header a lightlab program includes.
 *
 * It stands where <GL/glut.h> stands in the lecture's programs: the GL types,
 * enums and prototypes come from the system's <GL/gl.h>, and GLUT and the
 * three GLU helpers the slides use are declared here. Every function is
 * implemented by lightlab's runtime, which forwards the GL calls through one
 * dispatch table to the backend chosen with --backend (osmesa, egl, glfw).
 *
 * Values of the GLUT constants are freeglut's (freeglut_std.h), so a program
 * compiled against either header means the same thing.
 */
#ifndef LIGHTLAB_GLUT_H
#define LIGHTLAB_GLUT_H

#include <GL/gl.h>
#include <stdarg.h> /* va_list: glutInitErrorFunc */
#include <stdlib.h> /* exit(): freeglut_std.h includes it, and programs rely on it */

/* lightlab implements freeglut's API: programs that test for it find it. */
#define FREEGLUT 1
#define FREEGLUT_VERSION_2_0 1

#ifdef __cplusplus
extern "C" {
#endif

/* glutInitDisplayMode bits */
#define GLUT_RGB 0x0000
#define GLUT_RGBA 0x0000
#define GLUT_INDEX 0x0001
#define GLUT_SINGLE 0x0000
#define GLUT_DOUBLE 0x0002
#define GLUT_ACCUM 0x0004
#define GLUT_ALPHA 0x0008
#define GLUT_DEPTH 0x0010
#define GLUT_STENCIL 0x0020
#define GLUT_MULTISAMPLE 0x0080

/* glutSpecialFunc keys */
#define GLUT_KEY_F1 0x0001
#define GLUT_KEY_F2 0x0002
#define GLUT_KEY_F3 0x0003
#define GLUT_KEY_F4 0x0004
#define GLUT_KEY_F5 0x0005
#define GLUT_KEY_F6 0x0006
#define GLUT_KEY_F7 0x0007
#define GLUT_KEY_F8 0x0008
#define GLUT_KEY_F9 0x0009
#define GLUT_KEY_F10 0x000A
#define GLUT_KEY_F11 0x000B
#define GLUT_KEY_F12 0x000C
#define GLUT_KEY_LEFT 0x0064
#define GLUT_KEY_UP 0x0065
#define GLUT_KEY_RIGHT 0x0066
#define GLUT_KEY_DOWN 0x0067
#define GLUT_KEY_PAGE_UP 0x0068
#define GLUT_KEY_PAGE_DOWN 0x0069
#define GLUT_KEY_HOME 0x006A
#define GLUT_KEY_END 0x006B
#define GLUT_KEY_INSERT 0x006C

/* glutMouseFunc */
#define GLUT_LEFT_BUTTON 0x0000
#define GLUT_MIDDLE_BUTTON 0x0001
#define GLUT_RIGHT_BUTTON 0x0002
#define GLUT_DOWN 0x0000
#define GLUT_UP 0x0001

/* glutGet */
#define GLUT_WINDOW_X 0x0064
#define GLUT_WINDOW_Y 0x0065
#define GLUT_WINDOW_WIDTH 0x0066
#define GLUT_WINDOW_HEIGHT 0x0067
#define GLUT_WINDOW_DOUBLEBUFFER 0x0073
#define GLUT_SCREEN_WIDTH 0x00C8
#define GLUT_SCREEN_HEIGHT 0x00C9
#define GLUT_INIT_WINDOW_X 0x01F4
#define GLUT_INIT_WINDOW_Y 0x01F5
#define GLUT_INIT_WINDOW_WIDTH 0x01F6
#define GLUT_INIT_WINDOW_HEIGHT 0x01F7
#define GLUT_INIT_DISPLAY_MODE 0x01F8
#define GLUT_ELAPSED_TIME 0x02BC

/* freeglut's: entry, visibility, window close, cursors, key repeat, glutGet */
#define GLUT_LEFT 0x0000
#define GLUT_ENTERED 0x0001
#define GLUT_NOT_VISIBLE 0x0000
#define GLUT_VISIBLE 0x0001
#define GLUT_ACTION_EXIT 0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION 2
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
#define GLUT_VERSION 0x01FC
#define GLUT_FULL_SCREEN 0x01FF
#define GLUT_INIT_STATE 0x007C
#define GLUT_WINDOW_CURSOR 0x007A
#define GLUT_CURSOR_RIGHT_ARROW 0x0000
#define GLUT_CURSOR_LEFT_ARROW 0x0001
#define GLUT_CURSOR_INFO 0x0002
#define GLUT_CURSOR_DESTROY 0x0003
#define GLUT_CURSOR_HELP 0x0004
#define GLUT_CURSOR_CYCLE 0x0005
#define GLUT_CURSOR_SPRAY 0x0006
#define GLUT_CURSOR_WAIT 0x0007
#define GLUT_CURSOR_TEXT 0x0008
#define GLUT_CURSOR_CROSSHAIR 0x0009
#define GLUT_CURSOR_UP_DOWN 0x000A
#define GLUT_CURSOR_LEFT_RIGHT 0x000B
#define GLUT_CURSOR_INHERIT 0x0064
#define GLUT_CURSOR_NONE 0x0065
#define GLUT_CURSOR_FULL_CROSSHAIR 0x0066
#define GLUT_KEY_REPEAT_OFF 0x0000
#define GLUT_KEY_REPEAT_ON 0x0001
#define GLUT_KEY_REPEAT_DEFAULT 0x0002

/* glutGetModifiers */
#define GLUT_ACTIVE_SHIFT 0x0001
#define GLUT_ACTIVE_CTRL 0x0002
#define GLUT_ACTIVE_ALT 0x0004

/* freeglut's other constants, with freeglut_std.h's and freeglut_ext.h's values */
#define GLUT_ACTIVE_SUPER 0x0008
#define GLUT_ALLOW_DIRECT_CONTEXT 1
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207
#define GLUT_API_VERSION 4
#define GLUT_APPSTATUS_PAUSE 0x0001
#define GLUT_APPSTATUS_RESUME 0x0002
#define GLUT_AUX 0x1000
#define GLUT_AUX1 0x1000
#define GLUT_AUX2 0x2000
#define GLUT_AUX3 0x4000
#define GLUT_AUX4 0x8000
#define GLUT_BLUE 0x0002
#define GLUT_BORDERLESS 0x0800
#define GLUT_CAPTIONLESS 0x0400
#define GLUT_COMPATIBILITY_PROFILE 0x0002
#define GLUT_CORE_PROFILE 0x0001
#define GLUT_CREATE_NEW_CONTEXT 0
#define GLUT_CURSOR_BOTTOM_LEFT_CORNER 0x0013
#define GLUT_CURSOR_BOTTOM_RIGHT_CORNER 0x0012
#define GLUT_CURSOR_BOTTOM_SIDE 0x000D
#define GLUT_CURSOR_LEFT_SIDE 0x000E
#define GLUT_CURSOR_RIGHT_SIDE 0x000F
#define GLUT_CURSOR_TOP_LEFT_CORNER 0x0010
#define GLUT_CURSOR_TOP_RIGHT_CORNER 0x0011
#define GLUT_CURSOR_TOP_SIDE 0x000C
#define GLUT_DEBUG 0x0001
#define GLUT_DEVICE_IGNORE_KEY_REPEAT 0x0262
#define GLUT_DEVICE_KEY_REPEAT 0x0263
#define GLUT_DIRECT_RENDERING 0x01FE
#define GLUT_DISPLAY_MODE_POSSIBLE 0x0190
#define GLUT_FORCE_DIRECT_CONTEXT 3
#define GLUT_FORCE_INDIRECT_CONTEXT 0
#define GLUT_FORWARD_COMPATIBLE 0x0002
#define GLUT_FULLY_COVERED 0x0003
#define GLUT_FULLY_RETAINED 0x0001
#define GLUT_GAME_MODE_ACTIVE 0x0000
#define GLUT_GAME_MODE_DISPLAY_CHANGED 0x0006
#define GLUT_GAME_MODE_HEIGHT 0x0003
#define GLUT_GAME_MODE_PIXEL_DEPTH 0x0004
#define GLUT_GAME_MODE_POSSIBLE 0x0001
#define GLUT_GAME_MODE_REFRESH_RATE 0x0005
#define GLUT_GAME_MODE_WIDTH 0x0002
#define GLUT_GEOMETRY_VISUALIZE_NORMALS 0x0205
#define GLUT_GREEN 0x0001
#define GLUT_HAS_DIAL_AND_BUTTON_BOX 0x025B
#define GLUT_HAS_JOYSTICK 0x0264
#define GLUT_HAS_KEYBOARD 0x0258
#define GLUT_HAS_MOUSE 0x0259
#define GLUT_HAS_MULTI 1
#define GLUT_HAS_OVERLAY 0x0322
#define GLUT_HAS_SPACEBALL 0x025A
#define GLUT_HAS_TABLET 0x025C
#define GLUT_HIDDEN 0x0000
#define GLUT_INIT_FLAGS 0x0202
#define GLUT_INIT_MAJOR_VERSION 0x0200
#define GLUT_INIT_MINOR_VERSION 0x0201
#define GLUT_INIT_PROFILE 0x0203
#define GLUT_JOYSTICK_AXES 0x0267
#define GLUT_JOYSTICK_BUTTONS 0x0266
#define GLUT_JOYSTICK_BUTTON_A 0x0001
#define GLUT_JOYSTICK_BUTTON_B 0x0002
#define GLUT_JOYSTICK_BUTTON_C 0x0004
#define GLUT_JOYSTICK_BUTTON_D 0x0008
#define GLUT_JOYSTICK_POLL_RATE 0x0268
#define GLUT_KEY_ALT_L 0x0074
#define GLUT_KEY_ALT_R 0x0075
#define GLUT_KEY_BEGIN 0x006E
#define GLUT_KEY_CTRL_L 0x0072
#define GLUT_KEY_CTRL_R 0x0073
#define GLUT_KEY_DELETE 0x006F
#define GLUT_KEY_NUM_LOCK 0x006D
#define GLUT_KEY_SHIFT_L 0x0070
#define GLUT_KEY_SHIFT_R 0x0071
#define GLUT_KEY_SUPER_L 0x0076
#define GLUT_KEY_SUPER_R 0x0077
#define GLUT_LAYER_IN_USE 0x0321
#define GLUT_LUMINANCE 0x0200
#define GLUT_MENU_IN_USE 0x0001
#define GLUT_MENU_NOT_IN_USE 0x0000
#define GLUT_MENU_NUM_ITEMS 0x012C
#define GLUT_NORMAL 0x0000
#define GLUT_NORMAL_DAMAGED 0x0324
#define GLUT_NUM_BUTTON_BOX_BUTTONS 0x025F
#define GLUT_NUM_DIALS 0x0260
#define GLUT_NUM_MOUSE_BUTTONS 0x025D
#define GLUT_NUM_SPACEBALL_BUTTONS 0x025E
#define GLUT_NUM_TABLET_BUTTONS 0x0261
#define GLUT_OVERLAY 0x0001
#define GLUT_OVERLAY_DAMAGED 0x0325
#define GLUT_OVERLAY_POSSIBLE 0x0320
#define GLUT_OWNS_JOYSTICK 0x0265
#define GLUT_PARTIALLY_RETAINED 0x0002
#define GLUT_RED 0x0000
#define GLUT_RENDERING_CONTEXT 0x01FD
#define GLUT_SCREEN_HEIGHT_MM 0x00CB
#define GLUT_SCREEN_WIDTH_MM 0x00CA
#define GLUT_SKIP_STALE_MOTION_EVENTS 0x0204
#define GLUT_SPACEBALL_BUTTON_A 0x0001
#define GLUT_SPACEBALL_BUTTON_B 0x0002
#define GLUT_SPACEBALL_BUTTON_C 0x0004
#define GLUT_SPACEBALL_BUTTON_D 0x0008
#define GLUT_SPACEBALL_BUTTON_E 0x0010
#define GLUT_SRGB 0x1000
#define GLUT_STEREO 0x0100
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS 0x0206
#define GLUT_TRANSPARENT_INDEX 0x0323
#define GLUT_TRY_DIRECT_CONTEXT 2
#define GLUT_USE_CURRENT_CONTEXT 1
#define GLUT_VIDEO_RESIZE_HEIGHT 0x038D
#define GLUT_VIDEO_RESIZE_HEIGHT_DELTA 0x0389
#define GLUT_VIDEO_RESIZE_IN_USE 0x0385
#define GLUT_VIDEO_RESIZE_POSSIBLE 0x0384
#define GLUT_VIDEO_RESIZE_WIDTH 0x038C
#define GLUT_VIDEO_RESIZE_WIDTH_DELTA 0x0388
#define GLUT_VIDEO_RESIZE_X 0x038A
#define GLUT_VIDEO_RESIZE_X_DELTA 0x0386
#define GLUT_VIDEO_RESIZE_Y 0x038B
#define GLUT_VIDEO_RESIZE_Y_DELTA 0x0387
#define GLUT_WINDOW_ACCUM_ALPHA_SIZE 0x0072
#define GLUT_WINDOW_ACCUM_BLUE_SIZE 0x0071
#define GLUT_WINDOW_ACCUM_GREEN_SIZE 0x0070
#define GLUT_WINDOW_ACCUM_RED_SIZE 0x006F
#define GLUT_WINDOW_ALPHA_SIZE 0x006E
#define GLUT_WINDOW_BLUE_SIZE 0x006D
#define GLUT_WINDOW_BORDER_HEIGHT 0x01FB
#define GLUT_WINDOW_BORDER_WIDTH 0x01FA
#define GLUT_WINDOW_BUFFER_SIZE 0x0068
#define GLUT_WINDOW_COLORMAP_SIZE 0x0077
#define GLUT_WINDOW_DEPTH_SIZE 0x006A
#define GLUT_WINDOW_FORMAT_ID 0x007B
#define GLUT_WINDOW_GREEN_SIZE 0x006C
#define GLUT_WINDOW_HEADER_HEIGHT 0x01FB
#define GLUT_WINDOW_NUM_CHILDREN 0x0076
#define GLUT_WINDOW_NUM_SAMPLES 0x0078
#define GLUT_WINDOW_PARENT 0x0075
#define GLUT_WINDOW_RED_SIZE 0x006B
#define GLUT_WINDOW_RGBA 0x0074
#define GLUT_WINDOW_SRGB 0x007D
#define GLUT_WINDOW_STENCIL_SIZE 0x0069
#define GLUT_WINDOW_STEREO 0x0079
#define GLUT_XLIB_IMPLEMENTATION 13

/* Initialisation. glutInit also takes lightlab's options out of argv
 * (--backend, --size, --output, --info, --help), as GLUT takes -display. */
void glutInit(int *argcp, char **argv);
void glutInitDisplayMode(unsigned int mode);
void glutInitWindowSize(int width, int height);
void glutInitWindowPosition(int x, int y);
int glutCreateWindow(const char *title);

/* Callbacks */
void glutDisplayFunc(void (*func)(void));
void glutReshapeFunc(void (*func)(int width, int height));
void glutKeyboardFunc(void (*func)(unsigned char key, int x, int y));
void glutSpecialFunc(void (*func)(int key, int x, int y));
void glutMouseFunc(void (*func)(int button, int state, int x, int y));
void glutMotionFunc(void (*func)(int x, int y));
void glutIdleFunc(void (*func)(void));
void glutTimerFunc(unsigned int millis, void (*func)(int value), int value);

/* freeglut's other callbacks. In a window (--backend glfw) they fire as
 * freeglut fires them; offscreen there are no events, and they never fire.
 * The mouse wheel reaches glutMouseWheelFunc, or else glutMouseFunc as
 * buttons 3 (up) and 4 (down), as in freeglut. */
void glutKeyboardUpFunc(void (*func)(unsigned char key, int x, int y));
void glutSpecialUpFunc(void (*func)(int key, int x, int y));
void glutPassiveMotionFunc(void (*func)(int x, int y));
void glutEntryFunc(void (*func)(int state));
void glutVisibilityFunc(void (*func)(int state));
void glutCloseFunc(void (*func)(void));
void glutWMCloseFunc(void (*func)(void));
void glutMouseWheelFunc(void (*func)(int wheel, int direction, int x, int y));

/* The window. Offscreen each is accepted and changes nothing (the image has
 * the size of --size, else glutInitWindowSize); glutMainLoopEvent there runs
 * what glutMainLoop runs: the first frame, saved, and the program ends. */
void glutSetWindowTitle(const char *title);
void glutSetIconTitle(const char *title);
void glutReshapeWindow(int width, int height);
void glutPositionWindow(int x, int y);
void glutFullScreen(void);
void glutLeaveFullScreen(void);
void glutFullScreenToggle(void);
void glutShowWindow(void);
void glutHideWindow(void);
void glutIconifyWindow(void);
void glutSetCursor(int cursor);
void glutWarpPointer(int x, int y);
void glutIgnoreKeyRepeat(int ignore);
void glutSetKeyRepeat(int repeatMode);
int glutGetWindow(void);
void glutSetWindow(int window);
void glutDestroyWindow(int window);
void glutPostWindowRedisplay(int window);
void glutSetOption(GLenum what, int value);
void glutMainLoopEvent(void);

/* The loop */
void glutPostRedisplay(void);
void glutSwapBuffers(void);
void glutMainLoop(void);
void glutLeaveMainLoop(void);
int glutGet(GLenum what);
int glutGetModifiers(void);

/* Solids: the same vertices, normals, indices and draw calls as freeglut 3.x */
void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks);
void glutWireSphere(GLdouble radius, GLint slices, GLint stacks);
void glutSolidCube(GLdouble size);
void glutWireCube(GLdouble size);
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
void glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings);
void glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings);

/* freeglut's fonts. The bitmap fonts are the X11 fonts freeglut's were made
 * from (xfonts-base, xfonts-75dpi); the handles have the values freeglut
 * gives them on Windows: a program only passes them back to glutBitmap* and
 * glutStroke*. */
#define GLUT_STROKE_ROMAN ((void *)0x0000)
#define GLUT_STROKE_MONO_ROMAN ((void *)0x0001)
#define GLUT_BITMAP_9_BY_15 ((void *)0x0002)
#define GLUT_BITMAP_8_BY_13 ((void *)0x0003)
#define GLUT_BITMAP_TIMES_ROMAN_10 ((void *)0x0004)
#define GLUT_BITMAP_TIMES_ROMAN_24 ((void *)0x0005)
#define GLUT_BITMAP_HELVETICA_10 ((void *)0x0006)
#define GLUT_BITMAP_HELVETICA_12 ((void *)0x0007)
#define GLUT_BITMAP_HELVETICA_18 ((void *)0x0008)
/* The stroke fonts are X11's PEX Roman fonts (common/glut/fonts/), built as
 * GLUT built them: both are freeglut's exactly. */
void glutBitmapCharacter(void *font, int character);
void glutBitmapString(void *font, const unsigned char *string);
int glutBitmapWidth(void *font, int character);
int glutBitmapLength(void *font, const unsigned char *string);
int glutBitmapHeight(void *font);
void glutStrokeCharacter(void *font, int character);
void glutStrokeString(void *font, const unsigned char *string);
int glutStrokeWidth(void *font, int character);
GLfloat glutStrokeWidthf(void *font, int character);
int glutStrokeLength(void *font, const unsigned char *string);
GLfloat glutStrokeLengthf(void *font, const unsigned char *string);
GLfloat glutStrokeHeight(void *font);

/* Menus, with freeglut's rules (common/glut/menu.cpp). In a window (glfw)
 * an attached button opens the menu; offscreen the menus are kept and never
 * open, so their callbacks never run. */
int glutCreateMenu(void (*callback)(int value));
void glutDestroyMenu(int menu);
int glutGetMenu(void);
void glutSetMenu(int menu);
void glutAddMenuEntry(const char *label, int value);
void glutAddSubMenu(const char *label, int subMenu);
void glutChangeToMenuEntry(int item, const char *label, int value);
void glutChangeToSubMenu(int item, const char *label, int subMenu);
void glutRemoveMenuItem(int item);
void glutAttachMenu(int button);
void glutDetachMenu(int button);
void glutMenuStateFunc(void (*callback)(int state));
void glutMenuStatusFunc(void (*callback)(int status, int x, int y));
void glutMenuDestroyFunc(void (*callback)(void));
void glutSetMenuFont(int menu, void *font);
void *glutGetMenuData(void);
void glutSetMenuData(void *data);

/* The solids, freeglut 3.4's call for call (tests/trace compares them). */
void glutSolidTeapot(GLdouble size);
void glutWireTeapot(GLdouble size);
void glutSolidTeacup(GLdouble size);
void glutWireTeacup(GLdouble size);
void glutSolidTeaspoon(GLdouble size);
void glutWireTeaspoon(GLdouble size);
void glutSolidTetrahedron(void);
void glutWireTetrahedron(void);
void glutSolidOctahedron(void);
void glutWireOctahedron(void);
void glutSolidDodecahedron(void);
void glutWireDodecahedron(void);
void glutSolidIcosahedron(void);
void glutWireIcosahedron(void);
void glutSolidRhombicDodecahedron(void);
void glutWireRhombicDodecahedron(void);
void glutSolidSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale);
void glutWireSierpinskiSponge(int num_levels, GLdouble offset[3], GLdouble scale);
void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);

/* The rest of freeglut's API, so that every program links. lightlab has one
 * window and one GL 1.x compatibility context. Where a call has no meaning
 * there, it is accepted and does what freeglut does without the device or
 * the feature: the callbacks of devices lightlab has no way to read
 * (joystick, spaceball, dials, tablet, multi-touch) never fire; overlays,
 * colour maps and video resizing are unavailable, as freeglut reports them
 * on X11 (glutLayerGet(GLUT_OVERLAY_POSSIBLE) is 0); glutGet/glutDeviceGet
 * answer for lightlab's one window. glutCreateSubWindow stops the program
 * with a sentence (a second window is not lightlab's). */
void glutInitDisplayString(const char *displayMode);
void glutInitContextVersion(int majorVersion, int minorVersion);
void glutInitContextFlags(int flags);
void glutInitContextProfile(int profile);
void glutInitErrorFunc(void (*callback)(const char *fmt, va_list ap));
void glutInitWarningFunc(void (*callback)(const char *fmt, va_list ap));
void glutExit(void);
int glutCreateSubWindow(int window, int x, int y, int width, int height);
void glutPushWindow(void);
void glutPopWindow(void);
void glutSetWindowData(void *data);
void *glutGetWindowData(void);
void glutPositionFunc(void (*callback)(int x, int y));
void glutWindowStatusFunc(void (*callback)(int state));
void glutAppStatusFunc(void (*callback)(int event));
void glutInitContextFunc(void (*callback)(void));
void glutSpaceballMotionFunc(void (*callback)(int x, int y, int z));
void glutSpaceballRotateFunc(void (*callback)(int x, int y, int z));
void glutSpaceballButtonFunc(void (*callback)(int button, int state));
void glutButtonBoxFunc(void (*callback)(int button, int state));
void glutDialsFunc(void (*callback)(int dial, int value));
void glutTabletMotionFunc(void (*callback)(int x, int y));
void glutTabletButtonFunc(void (*callback)(int button, int state, int x, int y));
void glutMultiEntryFunc(void (*callback)(int id, int state));
void glutMultiButtonFunc(void (*callback)(int id, int x, int y, int button, int state));
void glutMultiMotionFunc(void (*callback)(int id, int x, int y));
void glutMultiPassiveFunc(void (*callback)(int id, int x, int y));
void glutJoystickFunc(void (*callback)(unsigned int buttons, int x, int y, int z), int pollInterval);
void glutForceJoystickFunc(void);
int glutJoystickNotWorking(int ident);
int glutJoystickGetNumAxes(int ident);
int glutJoystickGetNumButtons(int ident);
float glutJoystickGetDeadBand(int ident, int axis);
void glutJoystickSetDeadBand(int ident, int axis, float db);
float glutJoystickGetSaturation(int ident, int axis);
void glutJoystickSetSaturation(int ident, int axis, float st);
void glutJoystickSetMinRange(int ident, float *axes);
void glutJoystickSetMaxRange(int ident, float *axes);
void glutJoystickSetCenter(int ident, float *axes);
void glutJoystickGetMinRange(int ident, float *axes);
void glutJoystickGetMaxRange(int ident, float *axes);
void glutJoystickGetCenter(int ident, float *axes);
int glutDeviceGet(GLenum query);
int glutLayerGet(GLenum query);
int glutExtensionSupported(const char *extension);
void glutReportErrors(void);
typedef void (*GLUTproc)(void);
GLUTproc glutGetProcAddress(const char *procName);
int *glutGetModeValues(GLenum mode, int *size);
void glutSetVertexAttribCoord3(GLint attrib);
void glutSetVertexAttribNormal(GLint attrib);
void glutSetVertexAttribTexCoord2(GLint attrib);
void glutGameModeString(const char *string);
int glutEnterGameMode(void);
void glutLeaveGameMode(void);
int glutGameModeGet(GLenum query);
int glutVideoResizeGet(GLenum query);
void glutSetupVideoResizing(void);
void glutStopVideoResizing(void);
void glutVideoResize(int x, int y, int width, int height);
void glutVideoPan(int x, int y, int width, int height);
void glutSetColor(int color, GLfloat red, GLfloat green, GLfloat blue);
GLfloat glutGetColor(int color, int component);
void glutCopyColormap(int window);
void glutEstablishOverlay(void);
void glutRemoveOverlay(void);
void glutUseLayer(GLenum layer);
void glutPostOverlayRedisplay(void);
void glutPostWindowOverlayRedisplay(int window);
void glutShowOverlay(void);
void glutHideOverlay(void);
void glutOverlayDisplayFunc(void (*callback)(void));

/* GLU: the three helpers the lecture uses, with libGLU's arithmetic */
void gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ,
               GLdouble centerX, GLdouble centerY, GLdouble centerZ,
               GLdouble upX, GLdouble upY, GLdouble upZ);
void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar);
void gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top);
/* GLU's error codes (glu.h's values) and gluErrorString: the same strings as
 * libGLU for every GL error and GLU's own. */
#define GLU_INVALID_ENUM 100900
#define GLU_INVALID_VALUE 100901
#define GLU_OUT_OF_MEMORY 100902
#define GLU_INCOMPATIBLE_GL_VERSION 100903
#define GLU_INVALID_OPERATION 100904
const GLubyte *gluErrorString(GLenum errorCode);
#define GLU_VERSION 100800
#define GLU_EXTENSIONS 100801
const GLubyte *gluGetString(GLenum name);
void gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint *viewport);
GLint gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble *model, const GLdouble *proj,
                 const GLint *view, GLdouble *winX, GLdouble *winY, GLdouble *winZ);
GLint gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble *model, const GLdouble *proj,
                   const GLint *view, GLdouble *objX, GLdouble *objY, GLdouble *objZ);

/* GLU's quadrics (glu.h's names and values): the same GL calls as libGLU. */
#define GLU_SMOOTH 100000
#define GLU_FLAT 100001
#define GLU_NONE 100002
#define GLU_POINT 100010
#define GLU_LINE 100011
#define GLU_FILL 100012
#define GLU_SILHOUETTE 100013
#define GLU_OUTSIDE 100020
#define GLU_INSIDE 100021
#define GLU_ERROR 100103
#ifndef __glu_h__
#ifdef __cplusplus
struct GLUquadric;  /* libGLU's glu.h says class; a struct is the same type, and quadric.cpp defines one */
#else
typedef struct GLUquadric GLUquadric;
#endif
typedef GLUquadric GLUquadricObj;
#endif
GLUquadric *gluNewQuadric(void);
void gluDeleteQuadric(GLUquadric *quad);
void gluQuadricCallback(GLUquadric *quad, GLenum which, void (*callback)(void));
void gluQuadricDrawStyle(GLUquadric *quad, GLenum draw);
void gluQuadricNormals(GLUquadric *quad, GLenum normal);
void gluQuadricOrientation(GLUquadric *quad, GLenum orientation);
void gluQuadricTexture(GLUquadric *quad, GLboolean texture);
void gluSphere(GLUquadric *quad, GLdouble radius, GLint slices, GLint stacks);
void gluCylinder(GLUquadric *quad, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks);
void gluDisk(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops);
void gluPartialDisk(GLUquadric *quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops,
                    GLdouble start, GLdouble sweep);

#ifdef __cplusplus
}
#endif

#endif /* LIGHTLAB_GLUT_H */
