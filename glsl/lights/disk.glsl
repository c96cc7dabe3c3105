// The disk light (lighthouse/scene/lights/disk.py): an AreaLight record (lib/lights_pars.glsl)
// whose edges are the polygon it is integrated as, its half-axes its radius along both axes.
AreaLight disk_light(int i) { return area_light(DISK_BASE + i, NUM_DISK_LIGHTS); }
