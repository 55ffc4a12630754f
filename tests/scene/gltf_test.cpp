// gltf.hpp and mesh_io.hpp's polylines: the containers' framing, and every refusal named with no
// file left behind. (The files' validity is Khronos's validator's to judge: tests/apps,
// Cli.ExportGltfValidatesAndReadsBack.)

#include "quatviz/scene/gltf.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/mesh_io.hpp"
#include "quatviz/scene/shapes.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "quatviz_gltf_test";
  fs::create_directories(dir);
  return dir / name;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

GltfAnimation flight() {
  std::vector<double> times;
  std::vector<Pose<double>> poses;
  for (int i = 0; i < 4; ++i) {
    times.push_back(0.5 * i);
    poses.push_back({normalized(Quatd{1, 0.1 * i, 0, 0.2 * i}), Vec3<double>{{double(i), 0, 0}}});
  }
  return GltfAnimation::from_poses("flight", aircraft_mesh(1.0f), times, poses);
}

TEST(Gltf, TheBinaryContainerIsFramedAsTheSpecSays) {
  const fs::path p = scratch("framing.glb");
  write_gltf(p.string(), flight());
  std::ifstream f(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 28u);
  auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), bytes.size());  // the header's total length
  const std::uint32_t json = u32(12);
  EXPECT_EQ(json % 4, 0u);
  EXPECT_EQ(bytes.substr(16, 4), "JSON");
  EXPECT_EQ(bytes.substr(20 + json + 4, 4), std::string("BIN\0", 4));
  EXPECT_EQ(20 + json + 8 + u32(20 + json), bytes.size());
  EXPECT_NE(bytes.substr(20, json).find("\"path\":\"rotation\""), std::string::npos);
}

TEST(Gltf, RefusalsAreNamedAndLeaveNoFile) {
  GltfAnimation a = flight();
  EXPECT_NE(error_of([&] { write_gltf(scratch("x.fbx").string(), a); }).find("must end in .gltf or .glb"), std::string::npos);
  a.rotation.times.pop_back();
  EXPECT_NE(error_of([&] { write_gltf(scratch("counts.gltf").string(), a); }).find("3 times for 4 rotations"), std::string::npos);
  a = flight();
  a.rotation.interpolation = GltfInterpolation::kCubicSpline;  // without tangents
  EXPECT_NE(error_of([&] { write_gltf(scratch("tangents.gltf").string(), a); }).find("needs an in and an out tangent"), std::string::npos);
  a = flight();
  a.translation.times[2] = a.translation.times[1] + 1e-12;  // distinct in double, one float
  EXPECT_NE(error_of([&] { write_gltf(scratch("float.gltf").string(), a); }).find("translation time 3 (0.500000000001) is not after"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(scratch("float.gltf")));
  a = flight();
  a.rotation.values.clear(), a.rotation.times.clear();
  EXPECT_NE(error_of([&] { write_gltf(scratch("none.gltf").string(), a); }).find("no poses"), std::string::npos);
  EXPECT_NE(error_of([] { write_polylines({{Vec3<float>{}}}, scratch("one.obj")); }).find("polyline 1 has 1 point, fewer than 2"),
            std::string::npos);
  EXPECT_NE(error_of([] { write_polylines({}, scratch("empty.ply")); }).find("no polyline"), std::string::npos);
  EXPECT_NE(error_of([] { write_polylines({{Vec3<float>{}, Vec3<float>{{1, 0, 0}}}}, scratch("lines.stl")); }).find(".obj or .ply"),
            std::string::npos);
}

}  // namespace
}  // namespace qv
