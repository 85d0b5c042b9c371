/*
 * spotlight — "Fontes de Luz Direcionais (Holofotes)"
 *
 * Shows: light-colors' light plus a spotlight GL_LIGHT1 at (-2,0,0) aimed
 * along +x with a 45° cone, lighting the sphere's left side.
 * Equation: f_angatten = (V_obj·V_light)^a_l inside the cone
 *   (V_obj·V_light > cos θ_l), 0 outside; θ_l = 45°, a_l = 2.5.
 *   I = k_a·I_a + sum_l f_angatten,l·k_d·I_l·(N·L_l).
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
    GLfloat position0[] = {2.0,2.0,2.0,1.0};
    GLfloat white[] = {1.0,1.0,1.0,1.0};
    GLfloat black[] = {0.0,0.0,0.0,1.0};

    glLightfv(GL_LIGHT0,GL_POSITION,position0);
    glLightfv(GL_LIGHT0,GL_AMBIENT,black);
    glLightfv(GL_LIGHT0,GL_DIFFUSE,white);
    glLightfv(GL_LIGHT0,GL_SPECULAR,white);

    //define a posição e parâmetros da luz 1
    GLfloat position1[] = {-2.0,0.0,0.0,1.0};
    glLightfv(GL_LIGHT1,GL_POSITION,position1);
    glLightfv(GL_LIGHT1,GL_DIFFUSE,white);
    glLightfv(GL_LIGHT1,GL_SPECULAR,white);

    GLfloat direction[] = {1.0,0.0,0.0,0.0};
    glLightfv(GL_LIGHT1,GL_SPOT_DIRECTION,direction); //vetor direção
    glLightf(GL_LIGHT1,GL_SPOT_CUTOFF,45.0); //espalhamento angular
    glLightf(GL_LIGHT1,GL_SPOT_EXPONENT,2.5); //atenuação angular

    //ativa a iluminação
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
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
