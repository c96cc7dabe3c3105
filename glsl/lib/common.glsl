// Guards shared by every stage: nothing here may produce NaN or Inf for any input.

// N.L at or below this is the unlit side. Float rounding puts a light lying in a surface's plane at
// N.L = +-1e-8, and a specular term there (ks itself at shininess 0) would light a noise pattern
// (tests/stability/test_light_on_surface.py); exact/rays.py uses the same bound. Screen space's
// lighting pass defines its layout's own (gbuffer_layouts.py terminator: the stored normal's precision).
#ifndef TERMINATOR_EPS
#define TERMINATOR_EPS 1e-5
#endif

// Unit vector, or zero where v has (almost) no length: a zero-length normal or a light exactly on
// the surface then contributes nothing instead of NaN.
vec3 safe_normalize(vec3 v) {
    float len2 = dot(v, v);
    return len2 > 1e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

// x^a for x in [0, 1] with x^0 = 1 (GLSL leaves pow(0, 0) undefined).
float safe_pow(float x, float a) {
    x = clamp(x, 0.0, 1.0);
    if (a <= 0.0) return 1.0;
    return x <= 0.0 ? 0.0 : pow(x, a);
}

// GLSL's smoothstep is undefined for edge0 >= edge1; this one is a hard step there.
float safe_smoothstep(float edge0, float edge1, float x) {
    float t = clamp((x - edge0) / max(edge1 - edge0, 1e-6), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Built-ins for user GLSL (a custom model, --glsl and shaders: files), supplied to every pass that
// runs it: the scene's time in seconds and frame number, the image's size in pixels and the
// camera's position in world space (not the lighting space: u_eye is that).
uniform float u_time;
uniform int u_frame;
uniform vec2 u_resolution;
uniform vec3 u_camera_position;
