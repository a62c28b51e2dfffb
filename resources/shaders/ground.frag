#version 330 core
// Anti-aliased grid lines (minor every uStep, major every 5), the X (red) and Z (blue)
// axes, on a floor that fades into the background away from the dancers.
in vec2 vGround;
uniform float uStep;
uniform vec3 uCenter;
uniform float uFadeRadius;
out vec4 fragColor;

// `pixel` is the floor's size of one pixel (fwidth), shared by every line: one derivative.
float gridLine(vec2 p, float step, vec2 pixel) {
  vec2 distance = abs(fract(p / step - 0.5) - 0.5) * step / pixel;
  return 1.0 - min(min(distance.x, distance.y), 1.0);
}

void main() {
  float fade = 1.0 - smoothstep(uFadeRadius * 0.3, uFadeRadius, length(vGround - uCenter.xz));
  if (fade <= 0.0) discard;
  vec2 pixel = max(fwidth(vGround), vec2(1e-9));
  float minor = gridLine(vGround, uStep, pixel);
  float major = gridLine(vGround, uStep * 5.0, pixel);
  vec2 axis = abs(vGround) / pixel;
  float xAxis = 1.0 - min(axis.y, 1.0);
  float zAxis = 1.0 - min(axis.x, 1.0);

  vec3 color = vec3(0.25, 0.26, 0.28);
  color = mix(color, vec3(0.36, 0.37, 0.40), minor);
  color = mix(color, vec3(0.47, 0.48, 0.52), major);
  color = mix(color, vec3(0.70, 0.30, 0.30), xAxis);
  color = mix(color, vec3(0.30, 0.45, 0.75), zAxis);
  float lines = max(max(minor * 0.7, major * 0.9), max(xAxis, zAxis) * 0.9);
  fragColor = vec4(color, max(0.5, lines) * fade);
}
