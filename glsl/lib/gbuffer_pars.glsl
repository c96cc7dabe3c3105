// The geometry buffer post-processing reads (USE_GBUFFER): eye-space normal and eye-space depth
// (distance along the view axis), written to colour attachment 1 as vec4(normal, depth).
uniform mat4 u_model_view;
uniform mat3 u_normal_to_eye;
