#version 330 core
// A studio backdrop: lighter at the top, darker at the floor line.
in float vHeight;
out vec4 fragColor;
void main() {
  vec3 bottom = vec3(0.105, 0.11, 0.12);
  vec3 top = vec3(0.24, 0.25, 0.27);
  fragColor = vec4(mix(bottom, top, smoothstep(0.0, 1.0, vHeight)), 1.0);
}
