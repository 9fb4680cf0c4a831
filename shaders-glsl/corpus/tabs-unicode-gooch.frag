// Tabs for indentation and a non-ASCII comment (GLSL 1.20): Gooch warm/cool shading with mix().
#version 120

/* Schöne Grüße — π ≈ 3.14 ; „kühl“ → „warm“ */
uniform vec3	uLightDir;
uniform vec3	uWarm = vec3(0.6, 0.6, 0.0);	// gelblich
uniform vec3	uCool = vec3(0.0, 0.0, 0.6);	// bläulich
uniform vec3	uSurface = vec3(0.75);

varying	vec3	vNormal;

void main()
{
	vec3	n = normalize(vNormal);
	float	t = (dot(n, -normalize(uLightDir)) + 1.0) * 0.5;	// ∈ [0, 1]
	vec3	cool = uCool + 0.25 * uSurface;
	vec3	warm = uWarm + 0.5 * uSurface;
	gl_FragColor = vec4(mix(cool, warm, t), 1.0);
}
