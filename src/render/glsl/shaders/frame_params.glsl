// Camera, light and viewport of one frame (struct FrameParams of gpu_layout.glsl, generated
// from src/render/glsl/gpu_layout.txt; packed by gpu_params.cpp). The projection and the
// patterns' lock are the variant's (CS_ORTHOGRAPHIC, CS_PATTERN_LOCK): a test of a uniform
// would run both sides under llvmpipe's execution mask.
layout(std140, binding = 1) uniform FrameBlock { FrameParams F; };

// V at `point`, seen along `dir`: -dir, or towards the locked eye (PatternFrame::view).
vec3 pattern_view(vec3 point, vec3 dir) {
  if (CS_PATTERN_LOCK == PATTERN_LOCK_NONE) return -dir;
  return CS_PATTERN_LOCK == PATTERN_LOCK_ORTHOGRAPHIC ? F.pattern_back : normalize(F.pattern_eye - point);
}

// The primary ray through window position `frag` (pixels, y up as gl_FragCoord), as the
// CPU renderer's primary_ray: image plane [-aspect, aspect] x [-1, 1].
void primary_ray(vec2 frag, out vec3 origin, out vec3 dir) {
  vec2 p = (frag + F.sample_offset) / F.size;  // sample position in [0, 1]^2, y up
  float u = (2.0 * p.x - 1.0) * F.aspect;
  float v = 2.0 * p.y - 1.0;
  if (CS_ORTHOGRAPHIC == 1) {
    origin = F.eye + F.view_scale * (u * F.right + v * F.up);
    dir = -F.back;
  } else {
    origin = F.eye;
    dir = normalize(F.view_scale * (u * F.right + v * F.up) - F.back);
  }
}
