// The cel ramp over the serialized coefficient I' in [0, 1] (lighthouse/scene/ramps.py bakes it).
// Two methods give the same value for every I' (the table's size is a power of two):
//   USE_RAMP_TEXTURE: one texelFetch of entry floor(I' * RAMP_SIZE);
//   USE_RAMP_BRANCHES: the lecture's if/else chain over the bands' first entries.

#ifdef USE_RAMP_TEXTURE
uniform sampler2D u_ramp;  // RAMP_SIZE x 1, nearest

vec3 ramp(float x) {
    int i = clamp(int(floor(x * float(RAMP_SIZE))), 0, RAMP_SIZE - 1);
    return texelFetch(u_ramp, ivec2(i, 0), 0).rgb;
}
#endif

#ifdef USE_RAMP_BRANCHES
uniform float u_ramp_edges[NUM_RAMP_BANDS];  // ascending; edge[0] = 0
uniform vec3 u_ramp_values[NUM_RAMP_BANDS];

vec3 ramp(float x) {
    for (int i = NUM_RAMP_BANDS - 1; i > 0; --i) {
        if (x >= u_ramp_edges[i]) return u_ramp_values[i];
    }
    return u_ramp_values[0];
}
#endif
