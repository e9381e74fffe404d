#version 460

// docs:begin flat
// Per polygon: `flat` gives every fragment the colour lit at the triangle's provoking (first)
// vertex, so the whole polygon is lit once.
layout(location = 0) flat in vec3 v_color;
// docs:end flat
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(v_color, 1.0);
}
