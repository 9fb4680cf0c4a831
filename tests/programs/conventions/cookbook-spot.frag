// Cookbook family (third edition): a spot light with Direction, Exponent and Cutoff in radians.
#version 410
in vec3 Position;
in vec3 Normal;
uniform struct SpotLightInfo {
    vec3 Position;
    vec3 L;
    vec3 La;
    vec3 Direction;
    float Exponent;
    float Cutoff;
} Spot;
uniform struct MaterialInfo {
    vec3 Ka;
    vec3 Kd;
    vec3 Ks;
    float Shininess;
} Material;
layout (location = 0) out vec4 FragColor;
vec3 blinnPhongSpot(vec3 position, vec3 n) {
    vec3 ambient = Spot.La * Material.Ka;
    vec3 s = normalize(Spot.Position - position);
    float cosAng = dot(-s, normalize(Spot.Direction));
    float angle = acos(clamp(cosAng, -1.0, 1.0));
    vec3 diffuse = vec3(0.0);
    vec3 spec = vec3(0.0);
    if (angle < Spot.Cutoff) {
        float spotScale = pow(max(cosAng, 0.0), Spot.Exponent);
        float sDotN = max(dot(s, n), 0.0);
        diffuse = Material.Kd * sDotN;
        if (sDotN > 0.0) {
            vec3 v = normalize(-position);
            vec3 h = normalize(v + s);
            spec = Material.Ks * pow(max(dot(h, n), 0.0), Material.Shininess);
        }
        return ambient + spotScale * Spot.L * (diffuse + spec);
    }
    return ambient;
}
void main() {
    FragColor = vec4(blinnPhongSpot(Position, normalize(Normal)), 1.0);
}
