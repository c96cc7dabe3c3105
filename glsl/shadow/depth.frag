// Shadow pass, fragment stage: the depth a lookup compares against (lib/shadows.glsl). A
// directional map keeps the orthographic depth, linear already; a spot or point map keeps the
// distance to the light over the far plane, linear too, so its bias means the same at every
// distance and the six faces of a cube agree where they meet.
in vec3 v_world;
uniform vec4 u_origin;  // radial: (light position, 1 / far); orthographic: w <= 0

void main() {
    gl_FragDepth = u_origin.w > 0.0 ? length(v_world - u_origin.xyz) * u_origin.w : gl_FragCoord.z;
}
