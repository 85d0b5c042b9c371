/*
 * transparency — "Funções de Transparências"
 *
 * Shows: a green sphere (alpha 0.25) inside a blue one (alpha 0.5), blended
 * with glBlendFunc(GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA) exactly as on the
 * slide, where A = k_t is the transparency: the source is weighted by
 * (1 - k_t) and the framebuffer by k_t.
 * Equation: C = (1 - A)·C_src + A·C_dst, A = the material's diffuse alpha.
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

    //ativa a iluminação
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    //ativa transparência
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA);
}

void display(void)
{
    //limpa o buffer
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    //define que a matrix é a de modelo
    glMatrixMode(GL_MODELVIEW);

    //desenho a esfera de dentro
    GLfloat diffuse1[] = {0.0,0.65,0.0,0.25};
    GLfloat specular1[] = {0.9,0.9,0.9,0.25};
    GLfloat shininess1 = 65.0;
    glMaterialfv(GL_FRONT,GL_AMBIENT_AND_DIFFUSE,diffuse1);
    glMaterialfv(GL_FRONT,GL_SPECULAR,specular1);
    glMaterialf(GL_FRONT,GL_SHININESS,shininess1);
    glutSolidSphere(0.5,40,40);

    //desenho a esfera de fora
    GLfloat diffuse2[] = {0.0,0.0,0.65,0.5};
    GLfloat specular2[] = {0.9,0.9,0.9,0.5};
    GLfloat shininess2 = 65.0;
    glMaterialfv(GL_FRONT,GL_AMBIENT_AND_DIFFUSE,diffuse2);
    glMaterialfv(GL_FRONT,GL_SPECULAR,specular2);
    glMaterialf(GL_FRONT,GL_SHININESS,shininess2);
    glutSolidSphere(1.0,40,40);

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
