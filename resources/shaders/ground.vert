#version 330 core
// A square on the floor around the focus point; the fragment shader draws the grid.
layout(location = 0) in vec2 aCorner;
uniform mat4 uViewProjection;
uniform vec3 uCenter;
uniform float uHalfSize;
uniform float uFloor;
out vec2 vGround;

void main() {
  vec2 ground = uCenter.xz + aCorner * uHalfSize;
  vGround = ground;
  gl_Position = uViewProjection * vec4(ground.x, uFloor, ground.y, 1.0);
}
