// The rect light (lighthouse/scene/lights/rect.py): an AreaLight record (lib/lights_pars.glsl)
// with 4 edges, its half-axes half its width and height.
AreaLight rect_light(int i) { return area_light(RECT_BASE + i, NUM_RECT_LIGHTS); }
