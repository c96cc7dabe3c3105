// A custom model with uniforms of its own, for the invalid-scene cases.
uniform vec3 u_tint;
uniform sampler2D u_map;
uniform float u_gain = 0.5;  // has a default: a scene may leave it out
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return radiance * u_tint; }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return texture(u_map, vec2(0.5)).rgb * u_gain; }
