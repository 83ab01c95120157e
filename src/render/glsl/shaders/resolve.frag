// One sample's colour attachment into the texture a window shows (GlRenderer::render_to_texture):
// opaque, blended with the weight 1/spp (the blend colour's alpha) so that the samples average.
uniform sampler2D sample_colour;
layout(location = 0) out vec4 shown;
void main() { shown = vec4(texelFetch(sample_colour, ivec2(gl_FragCoord.xy), 0).rgb, 1.0); }
