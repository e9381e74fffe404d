#version 460
// A quad covering the viewport, with UVs from (0, 0) at the top left to (1, 1) at the bottom
// right, made from gl_VertexIndex alone (no vertex buffer).

layout(location = 0) out vec2 v_uv;

void main() {
    const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1),
                                   vec2(0, 1));
    v_uv = corners[gl_VertexIndex];
    // The viewport is flipped (y up), so the image's top row, v = 0, goes to y = +1.
    gl_Position = vec4(2.0 * v_uv.x - 1.0, 1.0 - 2.0 * v_uv.y, 0.0, 1.0);
}
