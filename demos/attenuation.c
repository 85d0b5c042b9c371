/*
 * attenuation — "Especificando os Coeficientes de atenuação Radial"
 *
 * Shows: the light of light-colors dimmed with distance.
 * Equation: f_radatten(d) = 1 / (a_0 + a_1·d + a_2·d²), a_0 = 0.5, a_1 = 0.2,
 *   a_2 = 0.15; I = k_a·I_a + f_radatten(d)·k_d·I_l·(N·L).
 *   d is 3 at the sphere point nearest the light's line of sight, where
 *   f_radatten = 1/(0.5 + 0.6 + 1.35) = 0.408.
 */
#include <lightlab/glut.h>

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

    //ativa a atenuação
    glLightf(GL_LIGHT0,GL_CONSTANT_ATTENUATION,0.5);
    glLightf(GL_LIGHT0,GL_LINEAR_ATTENUATION,0.2);
    glLightf(GL_LIGHT0,GL_QUADRATIC_ATTENUATION,0.15);

    //ativa a iluminação
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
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

    glutMainLoop();

    return 0;
}
