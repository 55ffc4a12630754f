#include "quatviz/scene/gltf.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/json.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv {
namespace {

// glTF's component types and buffer view targets.
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string base64(const std::vector<std::uint8_t>& data) {
  static constexpr char kTable[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0, b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < data.size() ? kTable[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kTable[v & 63] : '=';
  }
  return out;
}

// The one buffer, its views and accessors, as they are appended.
struct Builder {
  std::vector<std::uint8_t> bin;
  std::vector<std::string> views, accessors;

  // Appends raw floats or uints as a new view (4-byte aligned) and returns the view's index.
  template <class T>
  int view(const std::vector<T>& values, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size(), bytes = values.size() * sizeof(T);
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, values.data(), bytes);
    std::string v = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(bytes);
    if (target) v += ",\"target\":" + std::to_string(target);
    views.push_back(v + "}");
    return int(views.size() - 1);
  }
  // An accessor of `count` elements of `type` over a view, with min and max when given.
  int accessor(int view_index, int component, std::size_t count, const char* type, const std::vector<float>& lo = {},
               const std::vector<float>& hi = {}) {
    std::string a = "{\"bufferView\":" + std::to_string(view_index) + ",\"componentType\":" + std::to_string(component) +
                    ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"";
    auto list = [](const std::vector<float>& v) {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + json::number(double(v[i]));
      return s + "]";
    };
    if (!lo.empty()) a += ",\"min\":" + list(lo) + ",\"max\":" + list(hi);
    accessors.push_back(a + "}");
    return int(accessors.size() - 1);
  }
};

template <std::size_t N>
void bounds(const std::vector<float>& flat, std::vector<float>& lo, std::vector<float>& hi) {
  lo.assign(N, std::numeric_limits<float>::max());
  hi.assign(N, std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    lo[i % N] = std::min(lo[i % N], flat[i]);
    hi[i % N] = std::max(hi[i % N], flat[i]);
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? "," : "") + items[i];
  return s + "]";
}

void write_bytes(std::FILE* f, const void* data, std::size_t n, const std::string& path) {
  if (n && std::fwrite(data, 1, n, f) != n) throw Error("cannot write " + path + ": " + std::strerror(errno));
}

void write_u32(std::FILE* f, std::uint32_t v, const std::string& path) {
  const unsigned char b[4] = {static_cast<unsigned char>(v & 0xff), static_cast<unsigned char>((v >> 8) & 0xff),
                              static_cast<unsigned char>((v >> 16) & 0xff), static_cast<unsigned char>((v >> 24) & 0xff)};
  write_bytes(f, b, 4, path);
}

const char* interpolation_name(GltfInterpolation i) {
  return i == GltfInterpolation::kStep ? "STEP" : i == GltfInterpolation::kCubicSpline ? "CUBICSPLINE" : "LINEAR";
}

// The keyframe times in float seconds, checked.
std::vector<float> float_times(const std::vector<double>& times, const char* track) {
  std::vector<float> out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const float t = float(times[i]);
    if (!std::isfinite(t)) throw Error(std::string("write_gltf: ") + track + " time " + std::to_string(i + 1) + " is not finite in float");
    if (i > 0 && !(t > out.back()))
      throw Error(std::string("write_gltf: ") + track + " time " + std::to_string(i + 1) + " (" + detail::format_number(times[i]) +
                  ") is not after the one before once rounded to float seconds, as glTF needs");
    out.push_back(t);
  }
  return out;
}

}  // namespace

GltfAnimation GltfAnimation::from_poses(std::string name, Mesh mesh, const std::vector<double>& times,
                                        const std::vector<Pose<double>>& poses, GltfInterpolation interpolation) {
  GltfAnimation a;
  a.name = std::move(name);
  a.mesh = std::move(mesh);
  a.translation.times = a.rotation.times = times;
  a.translation.interpolation = a.rotation.interpolation = interpolation;
  for (const Pose<double>& p : poses) {
    a.translation.values.push_back(p.translation);
    a.rotation.values.push_back(p.rotation);
  }
  return a;
}

void write_gltf(const std::string& path, const GltfAnimation& a) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool binary = ext == ".glb";
  if (!binary && ext != ".gltf") throw Error("write_gltf: " + path + ": the file must end in .gltf or .glb");
  validate(a.mesh);
  if (a.mesh.triangles.empty()) throw Error("write_gltf: the mesh has no triangles");
  const GltfTranslationTrack& tt = a.translation;
  const GltfRotationTrack& rt = a.rotation;
  if (tt.values.empty() || rt.values.empty()) throw Error("write_gltf: no poses to animate");
  if (tt.times.size() != tt.values.size())
    throw Error("write_gltf: " + std::to_string(tt.times.size()) + " times for " + std::to_string(tt.values.size()) + " translations");
  if (rt.times.size() != rt.values.size())
    throw Error("write_gltf: " + std::to_string(rt.times.size()) + " times for " + std::to_string(rt.values.size()) + " rotations");
  if (tt.interpolation == GltfInterpolation::kCubicSpline)
    throw Error("write_gltf: cubic-spline translations are not written (sample them LINEAR)");
  const bool cubic = rt.interpolation == GltfInterpolation::kCubicSpline;
  if (cubic != !rt.in_tangents.empty() || cubic != !rt.out_tangents.empty() ||
      (cubic && (rt.in_tangents.size() != rt.values.size() || rt.out_tangents.size() != rt.values.size())))
    throw Error("write_gltf: a cubic-spline rotation track needs an in and an out tangent a keyframe, and only it takes them");

  const std::vector<float> t_times = float_times(tt.times, "translation"), r_times = float_times(rt.times, "rotation");
  std::vector<float> translations, rotations;
  for (std::size_t i = 0; i < tt.values.size(); ++i)
    for (double v : tt.values[i]) {
      if (!std::isfinite(float(v))) throw Error("write_gltf: translation " + std::to_string(i + 1) + " is not finite in float");
      translations.push_back(float(v));
    }
  auto push = [&rotations](const Quat<double>& q) { rotations.insert(rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)}); };
  Quat<double> previous{};
  for (std::size_t i = 0; i < rt.values.size(); ++i) {
    Quat<double> q = rt.values[i];
    const double sign = i > 0 && dot(q, previous) < 0 ? -1.0 : 1.0;
    q = q * sign;
    previous = q;
    const double n = norm(q);
    if (!std::isfinite(n) || !(n > 0)) throw Error("write_gltf: rotation " + std::to_string(i + 1) + " is not a rotation");
    // Values normalized in float (the validator checks unit length to float rounding); in
    // CUBICSPLINE each keyframe is (in-tangent, value, out-tangent).
    const Quat<float> qf = normalized(Quat<float>{float(q.w / n), float(q.x / n), float(q.y / n), float(q.z / n)});
    if (cubic) push(rt.in_tangents[i] * sign);
    rotations.insert(rotations.end(), {qf.x, qf.y, qf.z, qf.w});
    if (cubic) push(rt.out_tangents[i] * sign);
  }

  Builder b;
  std::vector<float> positions, normals, colors;
  for (const auto& v : a.mesh.positions) positions.insert(positions.end(), v.begin(), v.end());
  for (const auto& v : a.mesh.normals) normals.insert(normals.end(), v.begin(), v.end());
  for (const auto& c : a.mesh.colors) colors.insert(colors.end(), c.begin(), c.end());
  std::vector<std::uint32_t> indices;
  for (const auto& t : a.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  std::vector<float> lo, hi;
  bounds<3>(positions, lo, hi);
  const std::size_t nv = a.mesh.positions.size();
  const int pos = b.accessor(b.view(positions, kArrayBuffer), kFloat, nv, "VEC3", lo, hi);
  const int nor = b.accessor(b.view(normals, kArrayBuffer), kFloat, nv, "VEC3");
  const int col = colors.empty() ? -1 : b.accessor(b.view(colors, kArrayBuffer), kFloat, nv, "VEC4");
  std::uint32_t largest = 0;
  for (std::uint32_t i : indices) largest = std::max(largest, i);
  const int idx = b.accessor(b.view(indices, kElementArrayBuffer), kUnsignedInt, indices.size(), "SCALAR", {0.0f}, {float(largest)});
  const int t_input = b.accessor(b.view(t_times, 0), kFloat, t_times.size(), "SCALAR", {t_times.front()}, {t_times.back()});
  const int trans = b.accessor(b.view(translations, 0), kFloat, t_times.size(), "VEC3");
  const int r_input = b.accessor(b.view(r_times, 0), kFloat, r_times.size(), "SCALAR", {r_times.front()}, {r_times.back()});
  const int rot = b.accessor(b.view(rotations, 0), kFloat, rotations.size() / 4, "VEC4");
  while (b.bin.size() % 4) b.bin.push_back(0);

  std::string attributes = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor);
  if (col >= 0) attributes += ",\"COLOR_0\":" + std::to_string(col);
  const std::size_t first_value = cubic ? 4 : 0;
  const std::string buffer =
      "{\"byteLength\":" + std::to_string(b.bin.size()) +
      (binary ? std::string("}") : ",\"uri\":\"data:application/octet-stream;base64," + base64(b.bin) + "\"}");
  std::string json =
      "{\"asset\":{\"version\":\"2.0\",\"generator\":\"QuatViz\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
      "\"nodes\":[{\"name\":" + json::quoted(a.name) + ",\"mesh\":0,\"translation\":[" + json::number(translations[0]) + "," +
      json::number(translations[1]) + "," + json::number(translations[2]) + "],\"rotation\":[" + json::number(rotations[first_value]) + "," +
      json::number(rotations[first_value + 1]) + "," + json::number(rotations[first_value + 2]) + "," +
      json::number(rotations[first_value + 3]) + "]}],"
      "\"meshes\":[{\"name\":" + json::quoted(a.name) + ",\"primitives\":[{\"attributes\":{" + attributes + "},\"indices\":" +
      std::to_string(idx) + ",\"material\":0}]}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,1],\"metallicFactor\":0,\"roughnessFactor\":0.8}}],"
      "\"animations\":[{\"name\":\"motion\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}},"
      "{\"sampler\":1,\"target\":{\"node\":0,\"path\":\"rotation\"}}],\"samplers\":[{\"input\":" + std::to_string(t_input) +
      ",\"output\":" + std::to_string(trans) + ",\"interpolation\":\"" + interpolation_name(tt.interpolation) + "\"},{\"input\":" +
      std::to_string(r_input) + ",\"output\":" + std::to_string(rot) + ",\"interpolation\":\"" + interpolation_name(rt.interpolation) +
      "\"}]}],"
      "\"buffers\":[" + buffer + "],\"bufferViews\":" + join(b.views) + ",\"accessors\":" + join(b.accessors) + "}";

  OutputFile out(path);
  std::FILE* f = out.get();
  if (binary) {
    while (json.size() % 4) json += ' ';
    const auto total = std::uint32_t(12 + 8 + json.size() + 8 + b.bin.size());
    write_bytes(f, "glTF", 4, path);
    write_u32(f, 2, path);
    write_u32(f, total, path);
    write_u32(f, std::uint32_t(json.size()), path);
    write_bytes(f, "JSON", 4, path);
    write_bytes(f, json.data(), json.size(), path);
    write_u32(f, std::uint32_t(b.bin.size()), path);
    write_bytes(f, "BIN\0", 4, path);
    write_bytes(f, b.bin.data(), b.bin.size(), path);
  } else {
    json += '\n';
    write_bytes(f, json.data(), json.size(), path);
  }
  out.commit();
}

}  // namespace qv
