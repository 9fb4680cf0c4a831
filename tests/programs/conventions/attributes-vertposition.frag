// Attribute names after a `vert` prefix: a fixed sun and sky, in world space.
#version 120
varying vec3 fragNormal;
void main() {
    vec3 sun = normalize(vec3(0.4, 0.8, 0.6));
    float lit = max(dot(normalize(fragNormal), sun), 0.0);
    gl_FragColor = vec4(vec3(0.2, 0.2, 0.3) + vec3(0.9, 0.8, 0.6) * lit, 1.0);
}
