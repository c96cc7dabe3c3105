// Every lighting model; exactly one MODEL_* is defined, so only its chunk is compiled.
#include "serialize.glsl"
#include "ramp.glsl"
#include "lambert.glsl"
#include "half_lambert.glsl"
#include "phong.glsl"
#include "blinn_phong.glsl"
#include "cel.glsl"
#include "gooch.glsl"
