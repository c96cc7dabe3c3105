// Hull outline, vertex stage: the object again, each vertex pushed out along its hull normal
// (averaged over coincident positions, so creases don't split). With front faces culled, only
// the rim of the enlarged back shows around the object.
//   HULL_UNITS_WORLD: pushed by u_width world units; otherwise by u_width pixels on screen.
layout(location = POSITION_LOC) in vec3 a_position;
layout(location = NORMAL_LOC) in vec3 a_hull_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // world normals
uniform mat4 u_view_projection;
uniform float u_width;
uniform vec2 u_viewport;       // pixels

void main() {
    vec3 world = (u_model * vec4(a_position, 1.0)).xyz;
    vec3 n = u_normal_matrix * a_hull_normal;
    float len2 = dot(n, n);
    n = len2 > 1e-30 ? n * inversesqrt(len2) : vec3(0.0);
#ifdef HULL_UNITS_WORLD
    gl_Position = u_view_projection * vec4(world + u_width * n, 1.0);
#else
    // Constant on screen: offset the clip position along the normal's screen direction by
    // width pixels (2 / viewport per pixel in NDC, times w to undo the perspective divide).
    vec4 clip = u_view_projection * vec4(world, 1.0);
    vec2 dir = (u_view_projection * vec4(n, 0.0)).xy;
    float dlen2 = dot(dir, dir);
    dir = dlen2 > 1e-30 ? dir * inversesqrt(dlen2) : vec2(0.0);
    clip.xy += dir * (2.0 * u_width / u_viewport) * clip.w;
    gl_Position = clip;
#endif
}
