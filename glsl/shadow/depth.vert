// Shadow pass, vertex stage: one object into one view of a light's shadow map (frame/shadows.py).
layout(location = POSITION_LOC) in vec3 a_position;
#if defined(USE_ALPHA_MASK) && defined(USE_ALBEDO_MAP)
layout(location = UV_LOC) in vec2 a_uv;
out vec2 v_uv;  // a cut-out casts only where it is drawn (lib/alpha_mask.glsl)
#endif

uniform mat4 u_model;         // object to world
uniform mat4 u_light_matrix;  // world to the view's clip space
out vec3 v_world;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    gl_Position = u_light_matrix * world;
#if defined(USE_ALPHA_MASK) && defined(USE_ALBEDO_MAP)
    v_uv = a_uv;
#endif
}
