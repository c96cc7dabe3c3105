// Cut-outs (material.alpha_mode: mask; glTF's alphaMode MASK): a fragment whose alpha, the
// material's times the albedo map's, is under alpha_cutoff is not drawn, in every pass that draws
// the object (forward, screen space's geometry pass, the shadow maps), so a hole shows what is
// behind it and lets the light through. The reference does the same per ray (exact/rays.py).
#include "surface.glsl"
#include "albedo.glsl"
#ifdef USE_ALPHA_MASK
uniform float u_alpha;         // material.alpha
uniform float u_alpha_cutoff;  // material.alpha_cutoff

void alpha_test(vec2 uv) {
#ifdef USE_ALBEDO_MAP
    float alpha = u_alpha * texture(u_albedo_map, uv).a;
#else
    float alpha = u_alpha;
#endif
    if (alpha < u_alpha_cutoff) discard;
}
#endif
