// A custom model with no uniforms of its own.
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return radiance * albedo; }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return vec3(0.0); }
