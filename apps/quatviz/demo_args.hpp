#pragma once
// What `render`, `gallery` and `view` read alike: a WxH size, and a demo's parameters from
// --keys and the repeatable --set NAME=VALUE (Params::assign, which the viewer's script's `set`
// uses too).

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

#include "keyframes.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/demos/demo.hpp"

namespace qv::app {

struct Size {
  int width = 1280, height = 960;
};

// "WxH" with both sides in [min_side, 8192]; errors quote the text.
inline Size parse_size(std::string_view text, int min_side) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  auto parse = [](std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
  };
  if (x == std::string_view::npos || !parse(text.substr(0, x), w) || !parse(text.substr(x + 1), h))
    throw Error("--size: '" + std::string(text) + "' is not WxH (e.g. 1280x960)");
  if (w < min_side || h < min_side || w > 8192 || h > 8192)
    throw Error("--size: " + std::string(text) + " is outside " + std::to_string(min_side) + "x" +
                std::to_string(min_side) + " .. 8192x8192");
  return {w, h};
}

// The demo's parameters: its defaults, then the keyframes of `keys_file` (if any), then each
// --set in order; errors name the demo and the --set.
inline demos::Params demo_params(const demos::Demo& demo, const std::vector<std::string>& sets,
                                 std::string_view keys_file = {}) {
  demos::Params params = demo.default_params();
  if (!keys_file.empty()) load_keyframes(params, keys_file);
  for (const std::string& s : sets) {
    try {
      params.assign(s);
    } catch (const Error& e) {
      throw Error("demo " + demo.name + ": --set " + std::string(s) + ": " + e.what());
    }
  }
  return params;
}

}  // namespace qv::app
