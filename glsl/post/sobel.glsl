// The 3x3 Sobel operator, unnormalised (as scipy.ndimage.sobel): x = columns, y = rows.
// Returns (gx, gy) of each of the four channels. SOBEL_AT(image, p) reads a pixel: at() unless the
// includer decodes another way (the geometry buffer's layouts: lib/gbuffer_codec.glsl).
#ifndef SOBEL_AT
#define SOBEL_AT(image, q) at(image, q)
#endif
void sobel(sampler2D image, ivec2 p, out vec4 gx, out vec4 gy) {
    vec4 a = SOBEL_AT(image, p + ivec2(-1, -1)), b = SOBEL_AT(image, p + ivec2(0, -1));
    vec4 c = SOBEL_AT(image, p + ivec2(1, -1)), d = SOBEL_AT(image, p + ivec2(-1, 0));
    vec4 f = SOBEL_AT(image, p + ivec2(1, 0)), g = SOBEL_AT(image, p + ivec2(-1, 1));
    vec4 h = SOBEL_AT(image, p + ivec2(0, 1)), i = SOBEL_AT(image, p + ivec2(1, 1));
    gx = (c + 2.0 * f + i) - (a + 2.0 * d + g);
    gy = (g + 2.0 * h + i) - (a + 2.0 * b + c);
}
