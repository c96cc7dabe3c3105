// The 3x3 Sobel operator, unnormalised (as scipy.ndimage.sobel): x = columns, y = rows.
// Returns (gx, gy) of each of the four channels.
void sobel(sampler2D image, ivec2 p, out vec4 gx, out vec4 gy) {
    vec4 a = at(image, p + ivec2(-1, -1)), b = at(image, p + ivec2(0, -1)), c = at(image, p + ivec2(1, -1));
    vec4 d = at(image, p + ivec2(-1, 0)),                                   f = at(image, p + ivec2(1, 0));
    vec4 g = at(image, p + ivec2(-1, 1)),  h = at(image, p + ivec2(0, 1)),  i = at(image, p + ivec2(1, 1));
    gx = (c + 2.0 * f + i) - (a + 2.0 * d + g);
    gy = (g + 2.0 * h + i) - (a + 2.0 * b + c);
}
