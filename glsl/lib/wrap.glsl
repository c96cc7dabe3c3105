// Mirrored repeat (scene/samplers.py; glTF's MIRRORED_REPEAT): a map whose <ITS MACRO>_MIRROR is
// defined, as bvec2(u mirrored, v mirrored), reads through TEXEL_MIRRORED. moderngl's textures
// repeat or clamp only, so the coordinate is folded here into [0, 1], 1 - |mod(x, 2) - 1|, and the
// texture clamps on that axis: the texels and weights of GL_MIRRORED_REPEAT, whose texel past an
// edge is the edge's own. The mip level is chosen from the unfolded coordinate's derivatives: the
// folded one's turn back at a fold and would pick a sharper level along it (a visible seam).
vec2 mirror_uv(vec2 uv, bvec2 axes) {
    vec2 folded = 1.0 - abs(mod(uv, 2.0) - 1.0);
    return vec2(axes.x ? folded.x : uv.x, axes.y ? folded.y : uv.y);
}

#ifdef STAGE_VERTEX
// No derivatives in the vertex stage: the full-resolution level, as the unmirrored maps read there.
#define TEXEL_MIRRORED(s, uv, axes) textureLod(s, mirror_uv(uv, axes), 0.0)
#else
#define TEXEL_MIRRORED(s, uv, axes) textureGrad(s, mirror_uv(uv, axes), dFdx(uv), dFdy(uv))
#endif
