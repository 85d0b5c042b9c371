#version 110
// A fragment shader that does not compile (test_cli): two mistakes, whose
// info log lines become one sentence, and the program exits 1.
void main() {
    float unknown = undeclared_variable;
    gl_FragColor = vec3(1.0, 0.0, 0.0);
}
