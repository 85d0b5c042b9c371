/*
 * materials — "Parâmetros de Iluminação Global" (material properties)
 *
 * Shows: a yellow material (ambient = diffuse = (0.65,0.65,0)) with a white
 * highlight (specular 0.9, shininess 65) under global ambient 0.7.
 * Equation: I = k_a·I_a + k_d·I_l·(N·L) + k_s·I_l·(N·H)^n_s,
 *   k_a = k_d = (0.65,0.65,0), I_a = 0.7, k_s = 0.9, n_s = 65.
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

    //ativando luz ambiente global
    GLfloat global_ambient[]={0.7,0.7,0.7,1.0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);

    //define as propriedades de reflexão da superfície
    GLfloat diffuse[] = {0.65,0.65,0.0,1.0};
    GLfloat specular[] = {0.9,0.9,0.9,1.0};
    GLfloat shininess = 65.0;

    glMaterialfv(GL_FRONT,GL_AMBIENT_AND_DIFFUSE,diffuse);
    glMaterialfv(GL_FRONT,GL_SPECULAR,specular);
    glMaterialf(GL_FRONT,GL_SHININESS,shininess);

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
