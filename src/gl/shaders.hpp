#pragma once
// The renderer's GLSL 3.30 core shaders.

namespace qv::gl::shaders {

// Meshes and instanced spheres: a vertex is a_instance.xyz + a_instance.w · a_position (plain
// meshes get the constant instance (0, 0, 0, 1)); headlight Blinn-Phong with a fill light,
// two-sided (back faces shade with the flipped normal).
inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_instance;
layout(location = 4) in vec4 a_instance_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_color_source;  // 0: u_color, 1: per vertex, 2: per instance
uniform vec4 u_color;
uniform float u_opacity;
out vec3 v_normal;
out vec3 v_eye;
out vec4 v_color;
void main() {
  vec4 eye = u_view * vec4(a_instance.xyz + a_instance.w * a_position, 1.0);
  v_eye = eye.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_color = u_color_source == 2 ? a_instance_color : (u_color_source == 1 ? a_color : u_color);
  v_color.a *= u_opacity;
  gl_Position = u_projection * eye;
}
)";

inline constexpr const char* kMeshFragment = R"(#version 330 core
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
  vec3 v = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_eye);
  vec3 key = normalize(vec3(0.35, 0.55, 1.0));
  vec3 fill = normalize(vec3(-0.6, -0.25, 0.5));
  float diffuse = max(dot(n, key), 0.0);
  float fill_light = 0.22 * max(dot(n, fill), 0.0);
  float rim = 0.10 * pow(1.0 - max(dot(n, v), 0.0), 2.0);
  float specular = 0.30 * pow(max(dot(n, normalize(key + v)), 0.0), 48.0);
  vec3 rgb = v_color.rgb * (0.30 + 0.62 * diffuse + fill_light) + vec3(specular + rim);
  frag_color = vec4(min(rgb, vec3(1.0)), min(1.0, v_color.a + specular * v_color.a));
}
)";

// Wide lines: each segment becomes a screen-space quad u_viewport-aware, extended by half its
// width at both ends so joints have no gaps; dashes from the world arc length.
inline constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_width;
layout(location = 3) in float a_arc;
layout(location = 4) in float a_dash;
uniform mat4 u_view;
uniform mat4 u_projection;
out VS { vec4 color; float width; float arc; float dash; } v_out;
void main() {
  v_out.color = a_color;
  v_out.width = a_width;
  v_out.arc = a_arc;
  v_out.dash = a_dash;
  gl_Position = u_projection * (u_view * vec4(a_position, 1.0));
}
)";

inline constexpr const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in VS { vec4 color; float width; float arc; float dash; } g_in[];
out GS { vec4 color; float arc; float dash; } g_out;
uniform vec2 u_viewport;
uniform float u_depth_bias;
void main() {
  vec4 p[2] = vec4[2](gl_in[0].gl_Position, gl_in[1].gl_Position);
  if (p[0].w <= 1e-5 || p[1].w <= 1e-5) return;
  vec2 half_viewport = 0.5 * u_viewport;
  vec2 d = (p[1].xy / p[1].w - p[0].xy / p[0].w) * half_viewport;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  for (int i = 0; i < 2; ++i) {
    float w = 0.5 * g_in[i].width;
    vec2 extend = dir * w * (i == 0 ? -1.0 : 1.0);
    for (int side = -1; side <= 1; side += 2) {
      vec2 offset = (normal * float(side) * w + extend) / half_viewport;
      gl_Position = vec4(p[i].xy + offset * p[i].w, p[i].z - u_depth_bias * p[i].w, p[i].w);
      g_out.color = g_in[i].color;
      g_out.arc = g_in[i].arc;
      g_out.dash = g_in[i].dash;
      EmitVertex();
    }
  }
  EndPrimitive();
}
)";

inline constexpr const char* kLineFragment = R"(#version 330 core
in GS { vec4 color; float arc; float dash; } f_in;
out vec4 frag_color;
void main() {
  if (f_in.dash > 0.0 && fract(f_in.arc / f_in.dash) > 0.55) discard;
  frag_color = f_in.color;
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
