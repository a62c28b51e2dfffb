#version 330 core
// The studio backdrop, lighter at the top: one triangle over the whole view, its colour
// interpolated per vertex so the fragment shader only writes it.
uniform vec3 uBottom;
uniform vec3 uTop;
out vec3 vColor;

void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  // corner.y is -1 at the bottom edge and 3 beyond the top: the colour reaches uTop at y = 1.
  vColor = mix(uBottom, uTop, (corner.y + 1.0) * 0.5);
  gl_Position = vec4(corner, 0.0, 1.0);
}
