// Screen space, geometry pass (after forward.vert with SPACE_SCREEN: positions and normals in eye
// space): the surface each pixel shows, stored for the lighting pass (lib/gbuffer_codec.glsl).
// The normal and albedo are the forward pass's own (lib/fragment_surface.glsl): per face, the flat
// normal; two-sided, flipped on the back.
#include "lib/common.glsl"
#include "lib/surface.glsl"
#include "lib/fragment_surface.glsl"
#include "lib/gbuffer_codec.glsl"
#include "lib/alpha_mask.glsl"

uniform float u_object;  // the object's index: whose material the lighting pass applies here

layout(location = 0) out vec4 f_gbuffer;
layout(location = 1) out vec4 f_albedo_object;

void main() {
#ifdef USE_ALPHA_MASK
#ifdef USE_ALBEDO_MAP
    alpha_test(v_uv);
#else
    alpha_test(vec2(0.0));
#endif
#endif
    f_gbuffer = gbuffer_encode(fragment_normal(), -v_position.z);
    f_albedo_object = vec4(fragment_albedo(), u_object);
}
