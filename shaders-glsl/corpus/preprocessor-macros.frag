// GLSL 3.30 core: #ifdef/#if defined()/#elif/#else/#endif chains, #undef, ## token pasting, const int array size from a macro, nested macro use.
#version 330 core

#define QUALITY 2
#define USE_BANDS
#define NUM_BANDS 4
#define CONCAT(a, b) a##b
#define BAND_COLOR(n) CONCAT(kBand, n)
#define SQR(x) ((x) * (x))

const int kBandCount = NUM_BANDS;
const vec3 kBand0 = vec3(0.1, 0.1, 0.4);
const vec3 kBand1 = vec3(0.1, 0.5, 0.2);
const vec3 kBand2 = vec3(0.7, 0.6, 0.3);
const vec3 kBand3 = vec3(1.0, 1.0, 1.0);
const float kBandEdges[kBandCount] = float[kBandCount](0.0, 0.25, 0.5, 0.75);

in float vHeight;
out vec4 FragColor;

vec3 bandColor(float h)
{
    vec3 c = BAND_COLOR(0);
    if (h > kBandEdges[1]) c = BAND_COLOR(1);
    if (h > kBandEdges[2]) c = BAND_COLOR(2);
    if (h > kBandEdges[3]) c = BAND_COLOR(3);
    return c;
}

void main()
{
    float h = clamp(vHeight * 0.5 + 0.5, 0.0, 1.0);
#if defined(USE_BANDS) && QUALITY > 1
    vec3 c = bandColor(h);
#elif defined(USE_BANDS)
    vec3 c = BAND_COLOR(1);
#else
    vec3 c = vec3(h);
#endif
#undef USE_BANDS
#ifndef USE_BANDS
    c *= 1.0 - 0.2 * SQR(1.0 - h);
#endif
    FragColor = vec4(c, 1.0);
}
