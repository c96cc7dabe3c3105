// Lambert as a custom model: what lib/lambert.glsl computes, through the custom contract.
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    return radiance * albedo * max(dot(N, L), 0.0);
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return vec3(0.0); }
