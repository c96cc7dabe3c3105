// A surface's alpha, the material's times the albedo map's (material.alpha_mode: mask or blend).
// Cut-outs (mask; glTF's alphaMode MASK): a fragment whose alpha is under alpha_cutoff is not
// drawn, in every pass that draws the object (forward, screen space's geometry pass, the shadow
// maps), so a hole shows what is behind it and lets the light through. Blending (blend; glTF's
// BLEND): the forward pass writes the alpha with the colour, which the blend state composites over
// what is behind (frame/forward.py). The reference does the same per ray (exact/rays.py).
#include "surface.glsl"
#include "albedo.glsl"
#if defined(USE_ALPHA_MASK) || defined(USE_ALPHA_BLEND)
uniform float u_alpha;         // material.alpha

float surface_alpha(vec2 uv) {
#ifdef USE_ALBEDO_MAP
    return u_alpha * ALBEDO_TEXEL(uv).a;
#else
    return u_alpha;
#endif
}
#endif
#ifdef USE_ALPHA_MASK
uniform float u_alpha_cutoff;  // material.alpha_cutoff

void alpha_test(vec2 uv) {
    if (surface_alpha(uv) < u_alpha_cutoff) discard;
}
#endif
