/*
 * light-position — "Especificando a Posição e Tipo de uma Fonte de Luz"
 *
 * Shows: a local light (w = 1: GL_LIGHT1 at (2,0,3)) and a distant one
 * (w = 0: GL_LIGHT2 from direction (0,1,0)), both white; GL_LIGHT0 is off.
 * Equation: local: L = normalize(P_light - P); distant: L = normalize(P_light.xyz),
 *   the same for every vertex; I = k_a·I_a + sum_l k_d·I_l·(N·L_l).
 * The slide is a fragment: lights 1-7 default to black, so it is completed
 * with the next slide's colours (black ambient, white diffuse and specular)
 * and the init/display/main of the slides that follow.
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
    GLfloat light1_pos[] = {2.0,0.0,3.0,1.0}; //fonte local
    GLfloat light2_pos[] = {0.0,1.0,0.0,0.0}; //fonte distante
    GLfloat white[] = {1.0,1.0,1.0,1.0}; // completed from the next slide
    GLfloat black[] = {0.0,0.0,0.0,1.0}; // completed from the next slide

    glLightfv(GL_LIGHT1, GL_POSITION, light1_pos); //define posição da luz
    glLightfv(GL_LIGHT1,GL_AMBIENT,black); //contribuição ambiente
    glLightfv(GL_LIGHT1,GL_DIFFUSE,white); //contribuição difusa
    glLightfv(GL_LIGHT1,GL_SPECULAR,white); //contribuição especular
    glEnable(GL_LIGHT1);

    glLightfv(GL_LIGHT2, GL_POSITION, light2_pos); //define direção da luz
    glLightfv(GL_LIGHT2,GL_AMBIENT,black); //contribuição ambiente
    glLightfv(GL_LIGHT2,GL_DIFFUSE,white); //contribuição difusa
    glLightfv(GL_LIGHT2,GL_SPECULAR,white); //contribuição especular
    glEnable(GL_LIGHT2);

    glEnable(GL_LIGHTING); // completed: the slides enable lighting this way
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
