// Blinn-Phong as a custom model, reading the material uniforms as lib/blinn_phong.glsl does.
#include "lib/common.glsl"

vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    float NL = dot(N, L);
    if (NL <= TERMINATOR_EPS) return vec3(0.0);
    vec3 H = safe_normalize(L + V);
    return radiance * (u_kd * albedo * NL + u_ks * safe_pow(dot(N, H), u_blinn_exponent * u_shininess));
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return u_ka * albedo; }
