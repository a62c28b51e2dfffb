#version 330 core
// Instanced solids (bones, joints): a unit mesh placed by translation, rotation (quaternion)
// and per-axis scale.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 iTranslation;
layout(location = 3) in vec4 iRotation;
layout(location = 4) in vec3 iScale;
layout(location = 5) in vec4 iColor;

uniform mat4 uViewProjection;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColor;

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
  vec3 world = iTranslation + rotate(iRotation, aPosition * iScale);
  // Normals transform with the inverse scale (the inverse transpose of a scaling).
  vNormal = rotate(iRotation, normalize(aNormal / iScale));
  vWorld = world;
  vColor = iColor;
  gl_Position = uViewProjection * vec4(world, 1.0);
}
