// Shadow pass, fragment stage: the depth a lookup compares against (lib/shadows.glsl). A
// directional map keeps the orthographic depth the rasteriser writes, linear already (and with
// no write here: on llvmpipe writing gl_FragDepth made the pass 4x slower). A spot or point map
// (SHADOW_RADIAL) keeps the distance to the light over the far plane, linear too, so its bias means
// the same at every distance and the six faces of a cube agree where they meet.
#ifdef SHADOW_RADIAL
in vec3 v_world;
uniform vec4 u_origin;  // (light position, 1 / far)
#endif

#ifdef USE_ALPHA_MASK
#include "lib/common.glsl"
#include "lib/alpha_mask.glsl"
#ifdef USE_ALBEDO_MAP
in vec2 v_uv;
#endif
#endif

void main() {
#ifdef USE_ALPHA_MASK
#ifdef USE_ALBEDO_MAP
    alpha_test(v_uv);
#else
    alpha_test(vec2(0.0));
#endif
#endif
#ifdef SHADOW_RADIAL
    gl_FragDepth = length(v_world - u_origin.xyz) * u_origin.w;
#endif
}
