// Wrap diffuse: light wraps past the terminator, (N.L + w) / (1 + w), as skin and cloth scatter
// it; w = 0 is Lambert, w = 1 lights all but the very back. A Blinn-Phong highlight on top, from
// the material's own k_s, shininess and shading.blinn_exponent.
#include "lib/common.glsl"

uniform float u_wrap = 0.5;

vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    float wrapped = max((dot(N, L) + u_wrap) / (1.0 + u_wrap), 0.0);
    float NL = dot(N, L);
    float highlight = NL > TERMINATOR_EPS ? safe_pow(dot(N, safe_normalize(L + V)), u_blinn_exponent * u_shininess) : 0.0;
    return radiance * (u_kd * albedo * wrapped + u_ks * highlight);
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return u_ka * albedo; }
