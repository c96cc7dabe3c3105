// A custom model reading every material uniform a custom model is given (docs/custom-models.md):
// Blinn-Phong, its highlight tinted toward the surface colour by u_metallic and dimmed by
// u_roughness. tests/scene/test_shading_models.py changes each key and sees the render change.
#include "lib/common.glsl"

vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    float NL = dot(N, L);
    if (NL <= TERMINATOR_EPS) return vec3(0.0);
    vec3 H = safe_normalize(L + V);
    vec3 tint = mix(vec3(1.0), albedo, u_metallic) * (1.0 - 0.8 * u_roughness);
    return radiance * (u_kd * albedo * NL + u_ks * tint * safe_pow(dot(N, H), u_blinn_exponent * u_shininess));
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return u_ka * albedo; }
