/*
 * flat-smooth — "Funções de Rendering de Superfície"
 *
 * Shows: the emission sphere with glShadeModel(GL_FLAT), as on the slide:
 * each triangle takes the colour of one vertex (a strip's triangle k takes
 * vertex k+2's), so the 40x40 facets show. In a window, the s key switches
 * to GL_SMOOTH (Gouraud: colours interpolated across each triangle) and back.
 * Equation: I = I_surfemission + k_a·I_a + k_d·I_l·(N·L), once per triangle
 *   (GL_FLAT) or once per vertex and interpolated (GL_SMOOTH).
 * The keyboard function is lightlab's addition; the rest is the slide.
 */
#include <lightlab/glut.h>
#include <stdlib.h> /* exit, for Esc (lightlab's addition) */

void init(void)
{
    glClearColor(1.0,1.0,1.0,1.0); //define a cor de fundo
    glEnable(GL_DEPTH_TEST); //habilita o teste de profundidade

    glMatrixMode(GL_MODELVIEW); //define que a matrix é a model view
    glLoadIdentity(); //carrega a matrix de identidade
    gluLookAt(0.0,1.0,1.0, //posição da câmera
              0.0,0.0,0.0, //para onde a câmera aponta
              0.0,1.0,0.0); //vetor view-up

    glMatrixMode(GL_PROJECTION); //define que a matrix é a de projeção
    glLoadIdentity(); //carrega a matrix de identidade
    glOrtho(-2.0,2.0,-2.0,2.0,-2.0,2.0);
}

void lighting(void)
{
    //define a posição e parâmetros da luz 0
    GLfloat position[] = {2.0,2.0,2.0,1.0};
    GLfloat white[] = {1.0,1.0,1.0,1.0};
    GLfloat black[] = {0.0,0.0,0.0,1.0};

    glLightfv(GL_LIGHT0,GL_POSITION,position);
    glLightfv(GL_LIGHT0,GL_AMBIENT,black);
    glLightfv(GL_LIGHT0,GL_DIFFUSE,white);
    glLightfv(GL_LIGHT0,GL_SPECULAR,white);

    //superfície vai emitir luz
    GLfloat surface_emission[] = {0.25,0.25,0.25,1.0};
    glMaterialfv(GL_FRONT, GL_EMISSION, surface_emission);

    //ativa a iluminação
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    //ativa o rendering de intensidade constante
    glShadeModel(GL_FLAT);
}

//troca entre GL_FLAT e GL_SMOOTH com a tecla s; Esc termina (lightlab's addition)
void keyboard(unsigned char key, int x, int y)
{
    GLint model;
    if (key == 27) exit(0);
    if (key != 's' && key != 'S') return;
    glGetIntegerv(GL_SHADE_MODEL, &model);
    glShadeModel(model == GL_FLAT ? GL_SMOOTH : GL_FLAT);
    glutPostRedisplay();
}

void display(void)
{
    //limpa o buffer
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    //define que a matrix é a de modelo
    glMatrixMode(GL_MODELVIEW);
    glutSolidSphere(1.0, 40, 40);

    //força o desenho das primitivas
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(900, 900);
    glutCreateWindow("3D");

    init();
    lighting();
    glutDisplayFunc(&display); //registra função de desenho
    glutKeyboardFunc(&keyboard); // lightlab's addition: s toggles the shade model

    glutMainLoop();

    return 0;
}
