// Screen space, lighting pass: one full-screen triangle per object (scissored to its rectangle on
// screen), lighting the pixels whose geometry-buffer index is the object's with its material. The
// light loop and the model chunks are the forward pass's; the position is rebuilt from the depth.
#define GBUFFER_READ
#include "lib/common.glsl"
#include "lib/gbuffer_codec.glsl"
#include "lib/surface.glsl"
#include "lib/lights_pars.glsl"
#include "lib/models.glsl"
#include "lib/light_loop.glsl"

uniform sampler2D u_albedo_object;  // attachment 1: (albedo, object index)
uniform float u_object;

layout(location = 0) out vec4 f_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 albedo_object = texelFetch(u_albedo_object, p, 0);
    if (albedo_object.a != u_object) discard;  // exact: small integers are exact in floats
    vec3 P, N;
    gbuffer_surface(p, P, N);
    f_color = vec4(shade(make_surface(P, N, albedo_object.rgb)), 1.0);
}
