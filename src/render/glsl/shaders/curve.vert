// Curves as screen-aligned ribbons: each segment is a quad around its image, reaching half
// the width (plus the halo in the halo pass) plus a pixel beyond the segment on every side
// (round caps are cut from it in curve.frag). The fragment redoes cpu/curve_pass.cpp's
// arithmetic from the segment's ends.
layout(location = 0) in vec3 position;       // this end of the segment
layout(location = 1) in vec3 other;          // the other end
layout(location = 2) in vec3 tangent;        // the curve's unit tangent at this end
layout(location = 3) in vec2 side;           // x: edge (-1, +1); y: +1 at the first end, -1 at the second
layout(location = 4) in vec3 other_tangent;  // the tangent at the other end
layout(location = 5) in vec3 colour;         // the tint at this end (white: the model's colour)
layout(location = 6) in vec3 other_colour;   // the tint at the other end
uniform mat4 view_projection;
uniform float half_width;  // pixels
uniform float halo_width;  // pixels
uniform int halo_pass;
flat out vec3 end_a, end_b, tangent_a, tangent_b, tint_a, tint_b;
flat out vec2 pixel_a, pixel_b;  // window coordinates of the ends
void main() {
  vec4 p = view_projection * vec4(position, 1.0), q = view_projection * vec4(other, 1.0);
  vec2 here = (p.xy / p.w * 0.5 + 0.5) * F.size, there = (q.xy / q.w * 0.5 + 0.5) * F.size;
  bool first = side.y > 0.0;
  end_a = first ? position : other;
  end_b = first ? other : position;
  tangent_a = first ? tangent : other_tangent;
  tangent_b = first ? other_tangent : tangent;
  tint_a = first ? colour : other_colour;
  tint_b = first ? other_colour : colour;
  pixel_a = first ? here : there;
  pixel_b = first ? there : here;
  vec2 d = pixel_b - pixel_a;
  d = length(d) > 1e-6 ? normalize(d) : vec2(1.0, 0.0);
  float reach = half_width + (halo_pass == 1 ? halo_width : 0.0) + 1.0;
  vec2 out_px = here + (vec2(-d.y, d.x) * side.x - d * side.y) * reach;
  gl_Position = vec4((out_px / F.size * 2.0 - 1.0) * p.w, p.z, p.w);
}
