// Object space to clip space, and to the lighting space (SPACE_*).
uniform mat4 u_mvp;
#ifndef SPACE_OBJECT
uniform mat4 u_to_space;         // model (world) or model-view (eye)
uniform mat3 u_normal_to_space;  // its inverse transpose
#endif

void to_lighting_space(vec3 position, vec3 normal, out vec3 P, out vec3 N) {
#ifdef SPACE_OBJECT
    // Object space: the mesh as it is; the lights and the eye were moved in with the inverse model matrix.
    P = position;
    N = normal;
#else
    P = (u_to_space * vec4(position, 1.0)).xyz;
    N = u_normal_to_space * normal;
#endif
}
