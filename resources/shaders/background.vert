#version 330 core
// One triangle covering the screen, no vertex buffer needed.
out float vHeight;
void main() {
  vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  vHeight = corner.y;  // 0 at the bottom edge, 1 at the top
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
