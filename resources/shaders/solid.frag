#version 330 core
// Studio lighting: a warm key light, a cool fill, sky/ground ambient, a soft specular and a
// rim so that limbs read against the dark background.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vColor;

uniform vec3 uEye;

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 key = normalize(vec3(0.45, 0.85, 0.55));
  vec3 v = normalize(uEye - vWorld);
  vec3 fill = normalize(vec3(-0.6, 0.25, -0.4));
  float diffuse = max(dot(n, key), 0.0);
  float fillAmount = max(dot(n, fill), 0.0);
  vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.36, 0.39, 0.44), n.y * 0.5 + 0.5);
  float specular = pow(max(dot(n, normalize(key + v)), 0.0), 48.0) * 0.35;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.3;
  vec3 color = vColor.rgb * (ambient + diffuse * vec3(1.0, 0.96, 0.9) * 0.8 +
                             fillAmount * vec3(0.55, 0.65, 0.85) * 0.25) +
               vec3(specular) + rim * vec3(0.7, 0.8, 1.0);
  fragColor = vec4(color, vColor.a);
}
