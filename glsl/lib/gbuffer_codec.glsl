// The geometry buffer's encoding, by layout (exactly one GBUFFER_* is defined; the layouts are the
// table lighthouse/scene/gbuffer_layouts.py). Attachment 0 holds the eye normal, and the eye depth
// where the layout keeps a linear depth target; the depth-buffer layouts (GBUFFER_DEPTH_BUFFER)
// rebuild the position from the 24-bit depth buffer through the inverse projection instead.
// Attachment 1 (screen space alone) holds the albedo and the object's index.
// Writers: forward.frag (USE_GBUFFER) and deferred/geometry.frag; readers: deferred/lighting.frag
// and the post-process outlines, which see (eye normal, eye depth) whatever the layout.

#if defined(GBUFFER_F16_DEPTH) || defined(GBUFFER_OCT16_DEPTH)
#define GBUFFER_DEPTH_BUFFER
#endif

#ifdef GBUFFER_OCT16_DEPTH
// Octahedral normal (Cigolle et al. 2014, "A Survey of Efficient Representations for Independent
// Unit Vectors"): the unit sphere folded onto the square [-1, 1]^2, stored in [0, 1] unorms.
vec2 oct_wrap(vec2 v) {
    return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec2 oct_encode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.z >= 0.0 ? n.xy : oct_wrap(n.xy);
    return e * 0.5 + 0.5;
}

vec3 oct_decode(vec2 e) {
    e = e * 2.0 - 1.0;
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = oct_wrap(n.xy);
    return normalize(n);
}
#endif

// What a writer stores at attachment 0; zero normal: no surface (the background's clear value).
vec4 gbuffer_encode(vec3 eye_normal, float eye_depth) {
#if defined(GBUFFER_OCT16_DEPTH)
    return vec4(oct_encode(eye_normal), 0.0, 0.0);
#elif defined(GBUFFER_DEPTH_BUFFER)
    return vec4(eye_normal, 0.0);
#else
    return vec4(eye_normal, eye_depth);
#endif
}

#ifdef GBUFFER_READ
uniform sampler2D u_gbuffer;  // attachment 0
#ifdef GBUFFER_DEPTH_BUFFER
uniform sampler2D u_depth;    // the depth buffer, [0, 1]
#endif
uniform mat4 u_inverse_projection;

vec4 gbuffer_fetch(sampler2D image, ivec2 p) {
    return texelFetch(image, clamp(p, ivec2(0), textureSize(image, 0) - 1), 0);
}

// The eye-space point on the pixel's ray at eye depth ``depth``: the ray through the near and far
// points of the pixel (both projections: a perspective ray meets the eye, an orthographic one not).
vec3 eye_point(ivec2 p, float depth) {
    vec2 ndc = (vec2(p) + 0.5) / vec2(textureSize(u_gbuffer, 0)) * 2.0 - 1.0;
    vec4 a = u_inverse_projection * vec4(ndc, -1.0, 1.0);
    vec4 b = u_inverse_projection * vec4(ndc, 1.0, 1.0);
    vec3 near = a.xyz / a.w, far = b.xyz / b.w;
    return mix(near, far, (-depth - near.z) / (far.z - near.z));
}

#ifdef GBUFFER_DEPTH_BUFFER
vec3 depth_buffer_point(ivec2 p, float d) {
    vec2 ndc = (vec2(p) + 0.5) / vec2(textureSize(u_gbuffer, 0)) * 2.0 - 1.0;
    vec4 e = u_inverse_projection * vec4(ndc, d * 2.0 - 1.0, 1.0);
    return e.xyz / e.w;
}
#endif

// (eye normal, eye depth) at pixel p (clamped to the edge): what the post-process outlines read.
vec4 gbuffer_normal_depth(ivec2 p) {
    vec4 g = gbuffer_fetch(u_gbuffer, p);
#ifdef GBUFFER_DEPTH_BUFFER
    p = clamp(p, ivec2(0), textureSize(u_gbuffer, 0) - 1);
    float d = texelFetch(u_depth, p, 0).r;
    float depth = -depth_buffer_point(p, d).z;
    if (d >= 1.0) return vec4(0.0, 0.0, 0.0, depth);  // the background: no normal
#ifdef GBUFFER_OCT16_DEPTH
    return vec4(oct_decode(g.xy), depth);
#else
    return vec4(g.xyz, depth);
#endif
#else
    return g;
#endif
}

// The surface at pixel p for the light loop: eye-space position and unit normal.
void gbuffer_surface(ivec2 p, out vec3 P, out vec3 N) {
    vec4 g = gbuffer_fetch(u_gbuffer, p);
#if defined(GBUFFER_DEPTH_BUFFER)
    P = depth_buffer_point(p, texelFetch(u_depth, p, 0).r);
#ifdef GBUFFER_OCT16_DEPTH
    N = oct_decode(g.xy);
#else
    N = safe_normalize(g.xyz);
#endif
#else
    P = eye_point(p, g.w);
    N = safe_normalize(g.xyz);
#endif
}
#endif
