#version 110
// A fragment shader that compiles, but declares one of lightlab's uniforms
// with another type (test_cli: a sentence naming it, and exit 1).
uniform int ll_fog_exp_scale;
void main() {
    gl_FragColor = vec4(float(ll_fog_exp_scale), 0.0, 0.0, 1.0);
}
