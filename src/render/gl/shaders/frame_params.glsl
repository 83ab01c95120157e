// Camera, light and viewport of one frame (std140; C++ twin GpuFrameParams in gpu_params.h).
layout(std140, binding = 1) uniform FrameBlock {
  vec4 eye;         // world
  vec4 right, up, back;  // camera frame, world
  vec4 projection;  // x: 1 orthographic, y: tan(fov/2) or half view height, z: aspect
  vec4 viewport;    // width, height, sample offset from the pixel centre x, y (pixels, y up)
  vec4 light;       // towards the light, world, unit
  vec4 depth_range; // near, far planes, z: anti-aliasing spacing in pixels (0: off)
  // What the patterns are shaded with (render::PatternFrame): w 0 the camera's view,
  // 1 locked to a perspective eye at xyz, 2 locked to the view direction pattern_back.
  vec4 pattern_eye;
  vec4 pattern_back;
  vec4 pattern_up;  // image up of the patterns; w: silhouettes drawn here where N.V < w (locked)
} F;

// V at `point`, seen along `dir`: -dir, or towards the locked eye (PatternFrame::view).
vec3 pattern_view(vec3 point, vec3 dir) {
  if (F.pattern_eye.w < 0.5) return -dir;
  return F.pattern_eye.w > 1.5 ? F.pattern_back.xyz : normalize(F.pattern_eye.xyz - point);
}

// The primary ray through window position `frag` (pixels, y up as gl_FragCoord), as the
// CPU renderer's primary_ray: image plane [-aspect, aspect] x [-1, 1].
void primary_ray(vec2 frag, out vec3 origin, out vec3 dir) {
  vec2 p = (frag + F.viewport.zw) / F.viewport.xy;  // sample position in [0, 1]^2, y up
  float u = (2.0 * p.x - 1.0) * F.projection.z;
  float v = 2.0 * p.y - 1.0;
  if (F.projection.x > 0.5) {
    origin = F.eye.xyz + F.projection.y * (u * F.right.xyz + v * F.up.xyz);
    dir = -F.back.xyz;
  } else {
    origin = F.eye.xyz;
    dir = normalize(F.projection.y * (u * F.right.xyz + v * F.up.xyz) - F.back.xyz);
  }
}
