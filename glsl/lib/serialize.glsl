// The "serialized" Lambert coefficient I' = 0.5 N.L + 0.5: all of N.L's range [-1, 1] kept in [0, 1].
// A zero direction (a light on the surface) is no light: 0, not the 0.5 of a grazing one.
float serialized_lambert(vec3 N, vec3 L) {
    return dot(L, L) > 0.0 ? clamp(0.5 * dot(N, L) + 0.5, 0.0, 1.0) : 0.0;
}
