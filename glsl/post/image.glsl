// Pixel-exact image access for post-processing: texelFetch at integer coordinates, clamped to the
// edge (for a radius-1 kernel the same as SciPy's 'reflect' and 'nearest' border modes).
ivec2 pixel() { return ivec2(gl_FragCoord.xy); }

vec4 at(sampler2D image, ivec2 p) {
    return texelFetch(image, clamp(p, ivec2(0), textureSize(image, 0) - 1), 0);
}
