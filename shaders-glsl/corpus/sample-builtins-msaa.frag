#version 400
// The sample built-ins of GLSL 4.00 (section 7.1) on a 4-sample framebuffer: the shader runs
// once per sample (it reads gl_SamplePosition), each sample's colour is where that sample lies
// in the pixel and which samples the primitive covers, and the shader keeps samples 0 to 2 of
// what it covers (sample 3 keeps the clear colour): the resolved colour averages them.
out vec4 FragColor;

void main()
{
    gl_SampleMask[0] = gl_SampleMaskIn[0] & 7;
    FragColor = vec4(gl_SamplePosition, float(gl_SampleMaskIn[0]) / 8.0, float(gl_NumSamples) / 4.0);
}
