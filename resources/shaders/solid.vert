#version 330 core
// Instanced solids (bones, joints, trail): a unit mesh placed by translation, rotation
// (quaternion) and per-axis scale. With uShadow = 1 the body is flattened onto the floor
// along the light direction instead, as a contact shadow.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 iTranslation;
layout(location = 3) in vec4 iRotation;
layout(location = 4) in vec3 iScale;
layout(location = 5) in vec4 iColor;

uniform mat4 uViewProjection;
uniform int uShadow;
uniform float uFloor;
uniform vec3 uLightDir;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColor;
out float vHeight;

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
  vec3 world = iTranslation + rotate(iRotation, aPosition * iScale);
  // Normals transform with the inverse scale (the inverse transpose of a scaling).
  vNormal = rotate(iRotation, normalize(aNormal / iScale));
  vHeight = max(world.y - uFloor, 0.0);
  if (uShadow == 1) {
    world -= uLightDir * (vHeight / uLightDir.y);
    world.y = uFloor;
  }
  vWorld = world;
  vColor = iColor;
  gl_Position = uViewProjection * vec4(world, 1.0);
}
