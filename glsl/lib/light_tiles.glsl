// Screen space's light lists (USE_LIGHT_TILES): the point and spot lights whose range reaches some
// pixel of a square tile of u_tile_size pixels, binned on the CPU from each light's bounding
// sphere projected to the screen (lighthouse/frame/light_tiles.py). One R32I texture, rows of
// LIGHT_TEXTURE_WIDTH texels: texel 0 holds the number of lights with no range, which reach every
// pixel, and texels 1.. their indices; after them, tile t's first list entry and its count at two
// texels; then the lists. An entry is a light's index among the point lights followed by the spot
// lights. Directional lights are not listed (every pixel has them).
uniform isampler2D u_light_tiles;
uniform int u_tiles_x;    // tiles a row of the frame
uniform int u_tile_size;  // pixels a tile's side

int tile_texel(int k) {
    return texelFetch(u_light_tiles, ivec2(k % LIGHT_TEXTURE_WIDTH, k / LIGHT_TEXTURE_WIDTH), 0).r;
}

// (first entry, one past the last) of this fragment's tile; ``headers``: where the tiles' start.
ivec2 tile_lights(int headers) {
    ivec2 tile = ivec2(gl_FragCoord.xy) / u_tile_size;
    int t = headers + 2 * (tile.y * u_tiles_x + tile.x);
    int first = tile_texel(t);
    return ivec2(first, first + tile_texel(t + 1));
}
