// Light uniforms, one array per light type sized by the scene (NUM_*_LIGHTS), in lighting space.
// radiance = colour * intensity; attenuation = (constant, linear, quadratic) over world distances.

uniform float u_length_to_world;  // lighting-space length to world length (object space: the scale)

struct Incident {
    vec3 direction;  // unit, from the surface toward the light; zero when undefined
    vec3 radiance;   // already attenuated and cone-limited
};

float attenuate(vec3 att, float distance_space) {
    float d = distance_space * u_length_to_world;
    return 1.0 / max(att.x + att.y * d + att.z * d * d, 1e-6);
}

#if NUM_POINT_LIGHTS > 0
uniform vec3 u_point_position[NUM_POINT_LIGHTS];
uniform vec3 u_point_radiance[NUM_POINT_LIGHTS];
uniform vec3 u_point_attenuation[NUM_POINT_LIGHTS];

Incident point_light(int i, vec3 position) {
    vec3 to_light = u_point_position[i] - position;
    return Incident(safe_normalize(to_light), u_point_radiance[i] * attenuate(u_point_attenuation[i], length(to_light)));
}
#endif

#if NUM_DIR_LIGHTS > 0
uniform vec3 u_dir_direction[NUM_DIR_LIGHTS];  // unit, the way the light travels
uniform vec3 u_dir_radiance[NUM_DIR_LIGHTS];

Incident directional_light(int i) {
    return Incident(-u_dir_direction[i], u_dir_radiance[i]);
}
#endif

#if NUM_SPOT_LIGHTS > 0
uniform vec3 u_spot_position[NUM_SPOT_LIGHTS];
uniform vec3 u_spot_direction[NUM_SPOT_LIGHTS];  // unit axis of the cone
uniform vec3 u_spot_radiance[NUM_SPOT_LIGHTS];
uniform vec3 u_spot_attenuation[NUM_SPOT_LIGHTS];
uniform vec2 u_spot_cos[NUM_SPOT_LIGHTS];        // (cos inner, cos outer)

// An area light: only the surface inside the cone is lit, smoothly from the inner to the outer angle.
Incident spot_light(int i, vec3 position) {
    vec3 to_light = u_spot_position[i] - position;
    vec3 L = safe_normalize(to_light);
    float cone = safe_smoothstep(u_spot_cos[i].y, u_spot_cos[i].x, dot(-L, u_spot_direction[i]));
    return Incident(L, u_spot_radiance[i] * cone * attenuate(u_spot_attenuation[i], length(to_light)));
}
#endif
