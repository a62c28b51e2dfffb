#version 330 core
// Capsules drawn as one quad each: onion-skin bones and trail segments facing the camera
// (uMode 0), or bone shadows lying on the floor (uMode 1). Two triangles replace the
// hundreds of a meshed limb; the fragment shader cuts out the rounded outline. Software
// renderers spend their time per triangle, so this is what keeps ten onion skins cheap.
layout(location = 0) in vec2 aCorner;  // x: 0 at `from`, 1 at `to`; y: -1 or +1 across
layout(location = 1) in vec3 iFrom;
layout(location = 2) in vec3 iTo;
layout(location = 3) in vec3 iShape;   // radius at `from`, radius at `to`, 1 = round ends
layout(location = 4) in vec4 iColor;

uniform mat4 uViewProjection;
uniform vec3 uEye;
uniform int uMode;
uniform float uFloor;
uniform vec3 uLightDir;  // towards the light, for shadows
uniform float uPixelAngle;  // world size of one pixel at distance 1 from the eye

out vec2 vLocal;             // along the drawn segment, across it (world units)
flat out float vLength;      // the drawn segment's length
flat out vec3 vShape;
flat out vec4 vColor;
flat out float vPixel;       // world size of one pixel at the capsule: its soft edge

void main() {
  vec3 from = iFrom;
  vec3 to = iTo;
  vec3 facing;
  if (uMode == 1) {
    // Flatten the segment onto the floor along the light; the capsule lies on the floor.
    from -= uLightDir * (max(from.y - uFloor, 0.0) / uLightDir.y);
    to -= uLightDir * (max(to.y - uFloor, 0.0) / uLightDir.y);
    from.y = uFloor;
    to.y = uFloor;
    facing = vec3(0.0, 1.0, 0.0);
  } else {
    facing = normalize(uEye - 0.5 * (from + to));
    // Move both ends into the plane through the middle that faces the camera: the outline
    // seen from there is the capsule's silhouette, a disk when the bone points at the eye.
    vec3 middle = 0.5 * (from + to);
    from -= facing * dot(from - middle, facing);
    to -= facing * dot(to - middle, facing);
  }
  vec3 segment = to - from;
  float len = length(segment);
  vec3 axis;
  if (len > 1e-6) {
    axis = segment / len;
  } else {
    axis = abs(facing.y) < 0.9 ? normalize(cross(facing, vec3(0.0, 1.0, 0.0)))
                               : normalize(cross(facing, vec3(1.0, 0.0, 0.0)));
  }
  vec3 side = cross(axis, facing);
  float sideLength = length(side);
  side = sideLength > 1e-6 ? side / sideLength : vec3(1.0, 0.0, 0.0);
  float radius = max(iShape.x, iShape.y);
  float ends = iShape.z;
  float along = mix(-ends * iShape.x, len + ends * iShape.y, aCorner.x);
  float across = aCorner.y * radius;
  vec3 world = from + axis * along + side * across;
  vLocal = vec2(along, across);
  vLength = len;
  vShape = iShape;
  vColor = iColor;
  vPixel = uPixelAngle * max(distance(uEye, 0.5 * (from + to)), 1e-6);
  gl_Position = uViewProjection * vec4(world, 1.0);
}
