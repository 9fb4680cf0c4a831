// Tabs for indentation and a non-ASCII comment (GLSL 1.20): Lambert with a warm/cool Gooch tint.
#version 120

// Schöne Grüße — π ≈ 3.14, Gooch-Schattierung für Einsteiger
attribute vec3 aPosition;
attribute vec3 aNormal;

uniform mat4	uMVP;
uniform mat3	uNormalMatrix;

varying	vec3	vNormal;	// Normale im Augenraum

void main()
{
	vNormal = normalize(uNormalMatrix * aNormal);
	gl_Position = uMVP * vec4(aPosition, 1.0);
}
