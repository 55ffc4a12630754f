#include "keyframes.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "quat_input.hpp"
#include "quatviz/core/error.hpp"

namespace qv::app {

std::string keyframe_param(const demos::Params& params) {
  for (const auto& s : params.specs())
    if (s.kind == demos::ParamKind::kKeys) return s.name;
  return {};
}

void load_keyframes(demos::Params& params, std::string_view path) {
  const std::string name = keyframe_param(params);
  if (name.empty()) throw Error("--keys: this demo takes no keyframes");
  QuatInput input{std::string(path), /*times=*/true, /*strict=*/false, /*scalar_last=*/false, /*unflip=*/true};
  demos::KeyList keys;
  while (const auto row = input.next()) keys.push_back({row->t, row->q});
  try {
    params.set(name, keys);
  } catch (const Error& e) {
    throw Error(std::string(path) + ": " + e.what());
  }
}

void save_keyframes(const demos::KeyList& keys, std::string_view path) {
  const std::filesystem::path target{std::string(path)}, partial{std::string(path) + ".partial"};
  {
    std::ofstream out(partial);
    if (!out) throw Error(std::string(path) + ": cannot write");
    out << "t,w,x,y,z\n";
    char line[160];
    for (const auto& k : keys) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", k.time, k.q.w, k.q.x, k.q.y, k.q.z);
      out << line;
    }
    if (!out.flush()) {
      std::filesystem::remove(partial);
      throw Error(std::string(path) + ": write failed");
    }
  }
  std::filesystem::rename(partial, target);
}

}  // namespace qv::app
