#pragma once
// The renderer's GLSL 3.30 core shaders.

namespace qv::gl::shaders {

// The lighting every lit surface shares: a headlight key light and a fill light, Blinn–Phong
// with a rim term, two-sided (the caller passes the normal facing the viewer). Powers by
// squaring: llvmpipe evaluates pow() as exp(log()), several times dearer per pixel.
inline constexpr const char* kShading = R"(
float pow48(float x) { float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8; return x16 * x16 * x16; }
vec4 shade(vec3 n, vec3 v, vec4 color) {
  const vec3 key = vec3(0.2983, 0.4688, 0.8312);    // normalize(0.35, 0.55, 1.0)
  const vec3 fill = vec3(-0.7288, -0.3037, 0.6074);  // normalize(-0.6, -0.25, 0.5)
  float diffuse = max(dot(n, key), 0.0);
  float fill_light = 0.22 * max(dot(n, fill), 0.0);
  float edge = 1.0 - max(dot(n, v), 0.0);
  float rim = 0.10 * edge * edge;
  float specular = 0.30 * pow48(max(dot(n, normalize(key + v)), 0.0));
  vec3 rgb = color.rgb * (0.30 + 0.62 * diffuse + fill_light) + vec3(specular + rim);
  return vec4(min(rgb, vec3(1.0)), min(1.0, color.a + specular * color.a));
}
)";

// Meshes: positions, normals and per-vertex colours, scaled by the item's opacity.
inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_opacity;
out vec3 v_normal;
out vec3 v_eye;
out vec4 v_color;
void main() {
  vec4 eye = u_view * vec4(a_position, 1.0);
  v_eye = eye.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_color = vec4(a_color.rgb, a_color.a * u_opacity);
  gl_Position = u_projection * eye;
}
)";

// The fragment shaders' bodies; kShading goes between the version line and these.
inline constexpr const char* kMeshFragmentMain = R"(
in vec3 v_normal;
in vec3 v_eye;
in vec4 v_color;
uniform bool u_lit;
uniform bool u_orthographic;
out vec4 frag_color;
void main() {
  if (!u_lit) { frag_color = v_color; return; }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  frag_color = shade(n, u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_eye), v_color);
}
)";

// Spheres as impostors: each pixel ray-traced against the exact sphere (its front or, for the
// back half of a translucent ball, its back surface), with the true depth written and the
// silhouette faded over one pixel. Lighting as for meshes. What is rasterized is a 16-gon
// around the silhouette (kSphereCorners corners, a triangle strip): in perspective the tangent
// cone from the eye meets the sphere in a circle of radius r sqrt(d^2 - r^2) / d, at distance
// d - r^2 / d along the axis, and the polygon circumscribes that circle grown by 1.5 pixels (the
// fade reaches half a pixel out); in parallel projection it circumscribes the disc about the
// centre. Every pixel it covers is shaded, so a square would cost 40% more fill.
inline constexpr int kSphereCorners = 16;
inline constexpr const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 3) in vec4 a_instance;
layout(location = 4) in vec4 a_instance_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform bool u_orthographic;
uniform float u_pixel_world;
out vec3 v_center;
out float v_radius;
out vec3 v_point;
out vec4 v_color;
void main() {
  vec3 c = (u_view * vec4(a_instance.xyz, 1.0)).xyz;
  float r = a_instance.w;
  float pixel = u_pixel_world * (u_orthographic ? 1.0 : max(-c.z, 1e-3));
  float grown = r + 1.5 * pixel;
  float d = length(c);
  if (u_orthographic) {
    v_point = c + vec3(a_corner * grown, 0.0);
  } else if (d > 1.01 * grown) {
    vec3 axis = c / d;
    vec3 helper = abs(axis.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 u = normalize(cross(axis, helper));
    vec3 v = cross(axis, u);
    vec3 middle = axis * (d - grown * grown / d);
    float radius = grown * sqrt(d * d - grown * grown) / d;
    v_point = middle + (a_corner.x * u + a_corner.y * v) * radius;
  } else {
    // The eye is inside or at the sphere: a large square facing it through the centre.
    v_point = c + vec3(a_corner * r * 8.4, 0.0);
  }
  v_center = c;
  v_radius = r;
  v_color = a_instance_color;
  gl_Position = u_projection * vec4(v_point, 1.0);
}
)";

inline constexpr const char* kSphereFragmentMain = R"(
in vec3 v_center;
in float v_radius;
in vec3 v_point;
in vec4 v_color;
uniform mat4 u_projection;
uniform bool u_orthographic;
uniform bool u_back;          // the far surface (a translucent ball's back half)
uniform float u_pixel_world;  // world size of a pixel at unit depth (perspective) or anywhere (ortho)
out vec4 frag_color;
void main() {
  vec3 ro = u_orthographic ? vec3(v_point.xy, 0.0) : vec3(0.0);
  vec3 rd = u_orthographic ? vec3(0.0, 0.0, -1.0) : normalize(v_point);
  vec3 oc = ro - v_center;
  float b = dot(oc, rd);
  float miss = sqrt(max(dot(oc, oc) - b * b, 0.0));  // the ray's distance from the centre
  float pixel = u_pixel_world * (u_orthographic ? 1.0 : max(-v_center.z, 1e-3));
  float coverage = clamp((v_radius - miss) / pixel + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float h = sqrt(max(v_radius * v_radius - miss * miss, 0.0));
  float t = u_back ? -b + h : -b - h;
  vec3 hit = ro + t * rd;
  vec3 n = (hit - v_center) / v_radius;
  if (u_back) n = -n;
  vec4 clip = u_projection * vec4(hit, 1.0);
  gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
  vec4 c = shade(n, -rd, v_color);
  frag_color = vec4(c.rgb, c.a * coverage);
}
)";

// Wide lines: the renderer expands each segment into a screen-space quad on the CPU (clip
// coordinates in, so nothing is transformed here); the fragment shader fades the outer pixel
// by its distance across the line and cuts world-length dashes.
inline constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_arc_dash;
layout(location = 3) in vec2 a_across_half;
out vec4 v_color;
out vec2 v_arc_dash;
out vec2 v_across_half;
void main() {
  v_color = a_color;
  v_arc_dash = a_arc_dash;
  v_across_half = a_across_half;
  gl_Position = a_clip;
}
)";

inline constexpr const char* kLineFragment = R"(#version 330 core
in vec4 v_color;
in vec2 v_arc_dash;
in vec2 v_across_half;
uniform int u_part;  // 1: the line's full pixels (with depth), 2: its faded edge (without)
out vec4 frag_color;
void main() {
  if (v_arc_dash.y > 0.0 && fract(v_arc_dash.x / v_arc_dash.y) > 0.55) discard;
  float coverage = clamp(v_across_half.y + 0.5 - abs(v_across_half.x), 0.0, 1.0);
  bool core = coverage >= 0.999;
  if (coverage <= 0.0 || (u_part == 1 && !core) || (u_part == 2 && core)) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

// Text: pixel-space quads sampling the glyph atlas's coverage.
inline constexpr const char* kTextVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pixel.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_viewport.y * 2.0, 0.0, 1.0);
}
)";

inline constexpr const char* kTextFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
  float coverage = texture(u_atlas, v_uv).r;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

}  // namespace qv::gl::shaders
