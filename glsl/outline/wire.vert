// Wireframe outline, vertex stage: the view's silhouette and open edges as lines (outlines.py picks
// them; each end carries the normal of the face beside the edge that faces the eye).
// A line lies on its edge, but the face beside it climbs toward the eye within the line's width, so
// the line is pulled toward the eye by the depth that face gains over half the width and a pixel
// (its slope per pixel: the pixel's size at this depth times the tangent of the face's angle to the
// eye) — polygon offset's slope term, computed here and capped at MAX_TANGENT, because a face seen
// edge-on has a slope without bound, and an unbounded pull brings hidden edges in front of the
// surfaces that hide them. The pull is along the eye ray, so the line stays where it is on screen.
layout(location = POSITION_LOC) in vec3 a_position;
layout(location = NORMAL_LOC) in vec3 a_normal;

uniform mat4 u_model_view;
uniform mat3 u_normal_to_eye;
uniform mat4 u_projection;
uniform float u_width;     // pixels
uniform vec2 u_viewport;   // pixels

const float MAX_TANGENT = 16.0;  // faces closer than atan(1 / 16), 3.6 degrees, to edge-on count as that

void main() {
    vec4 eye = u_model_view * vec4(a_position, 1.0);
    vec3 n = u_normal_to_eye * a_normal;
    bool perspective = u_projection[2][3] != 0.0;
    vec3 to_eye = perspective ? -eye.xyz : vec3(0.0, 0.0, 1.0);
    float len = length(n) * length(to_eye);
    float cosine = len > 1e-30 ? abs(dot(n, to_eye)) / len : 0.0;  // no face: as steep as allowed
    float sine = sqrt(max(1.0 - cosine * cosine, 0.0));
    float tangent = sine < MAX_TANGENT * cosine ? sine / cosine : MAX_TANGENT;
    float depth = perspective ? -eye.z : 1.0;
    float pixel = 2.0 * depth / (u_projection[1][1] * u_viewport.y);  // eye units across one pixel
    float pull = (0.5 * u_width + 1.0) * pixel * tangent;
    if (perspective) {
        eye.xyz *= 1.0 - min(pull / depth, 0.5);  // along the ray; never half way to the eye or past
    } else {
        eye.z += pull;
    }
    gl_Position = u_projection * eye;
}
