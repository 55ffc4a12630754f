#include "keyframes.hpp"

#include <cstdio>

#include "quat_input.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::app {

void load_keyframes(demos::Params& params, std::string_view path) {
  const std::string name = demos::keyframe_param(params);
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
  OutputFile out{std::string(path)};
  std::fputs("t,w,x,y,z\n", out.get());
  for (const auto& k : keys)
    std::fprintf(out.get(), "%.17g,%.17g,%.17g,%.17g,%.17g\n", k.time, k.q.w, k.q.x, k.q.y, k.q.z);
  out.commit();
}

}  // namespace qv::app
