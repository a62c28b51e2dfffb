#version 330 core
// The rounded outline of a capsule quad (see capsule.vert) with an anti-aliased edge, shaded
// as a tube, brighter along its middle (onion skins, trail), or as a flat contact shadow.
in vec2 vLocal;
flat in float vLength;
flat in vec3 vShape;
flat in vec4 vColor;
flat in float vPixel;

uniform int uMode;
uniform float uShadowAlpha;

out vec4 fragColor;

void main() {
  float t = vLength > 0.0 ? clamp(vLocal.x / vLength, 0.0, 1.0) : 0.0;
  float radius = mix(vShape.x, vShape.y, t);
  float beyond = (vLocal.x - clamp(vLocal.x, 0.0, vLength)) * vShape.z;
  float distance = length(vec2(beyond, vLocal.y));
  if (uMode == 1) {
    // Shadows: a hard edge, so the stencil lets each floor pixel darken exactly once.
    if (distance > radius) discard;
    fragColor = vec4(0.02, 0.02, 0.03, uShadowAlpha);
    return;
  }
  float edge = max(vPixel, 1e-9);
  float coverage = clamp((radius - distance) / edge + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  // How much the tube's surface faces the viewer here: 1 on its axis, 0 at its outline.
  float s = clamp(distance / max(radius, 1e-9), 0.0, 1.0);
  float light = 0.5 + 0.5 * sqrt(1.0 - s * s);
  fragColor = vec4(vColor.rgb * light, clamp(vColor.a * coverage, 0.0, 1.0));
}
