// The quatviz Python extension: the demos' descriptions, and their scenes rendered headless into
// (H, W, 3) uint8 arrays (built where the GL renderer is, QUATVIZ_PYTHON_RENDER).

#include "arrays.hpp"

#ifdef QUATVIZ_PYTHON_RENDER
#include <algorithm>
#include <optional>

#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/platform/headless_context.hpp"

namespace qv::python {
namespace {

py::list demo_list() {
  py::list out;
  for (const demos::Demo& d : demos::all_demos()) {
    py::list params;
    for (const demos::ParamSpec& s : d.params) {
      py::dict p;
      p["name"] = s.name;
      p["kind"] = std::string(demos::to_string(s.kind));
      p["help"] = s.help;
      if (s.kind == demos::ParamKind::kNumber || s.kind == demos::ParamKind::kInteger) {
        p["min"] = s.min;
        p["max"] = s.max;
      }
      if (s.kind == demos::ParamKind::kChoice) p["choices"] = s.choices;
      demos::Params defaults(std::span<const demos::ParamSpec>(&s, 1));
      p["default"] = defaults.text(s.name);
      params.append(p);
    }
    py::dict m;
    m["name"] = d.name, m["title"] = d.title, m["caption"] = d.caption, m["section"] = d.section;
    m["duration"] = d.duration;
    m["params"] = params;
    out.append(m);
  }
  return out;
}

py::array render_demo(const std::string& name, int width, int height, double time, const py::dict& params, int samples) {
  const demos::Demo& d = demos::find_demo(name);
  demos::Params p = d.default_params();
  for (const auto& [key, value] : params) {
    std::string k = py::str(key);
    std::replace(k.begin(), k.end(), '_', '-');
    const demos::ParamSpec& s = p.spec(k);
    if (py::isinstance<py::bool_>(value) && s.kind == demos::ParamKind::kToggle) p.set(k, demos::ParamValue(value.cast<bool>()));
    else if (py::isinstance<py::int_>(value) && s.kind == demos::ParamKind::kInteger) p.set(k, demos::ParamValue(value.cast<long>()));
    else if ((py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) && s.kind == demos::ParamKind::kNumber)
      p.set(k, demos::ParamValue(value.cast<double>()));
    else p.set_text(k, std::string(py::str(value)));
  }
  if (!(width > 0 && height > 0 && width <= 8192 && height <= 8192))
    throw Error("render: size " + std::to_string(width) + "x" + std::to_string(height) + " (each side 1 to 8192)");
  const Figure f = demos::build_scene(d, p, time);
  gl::Image image;
  {
    py::gil_scoped_release release;
    static std::optional<platform::HeadlessContext> context;
    static std::optional<gl::Renderer> renderer;
    if (!context) context.emplace(), renderer.emplace();
    context->make_current();
    image = renderer->render(f, width, height, samples);
  }
  py::array_t<std::uint8_t> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
  std::uint8_t* o = out.mutable_data();
  for (std::size_t i = 0; i < std::size_t(image.width) * std::size_t(image.height); ++i)
    for (int c = 0; c < 3; ++c) o[3 * i + std::size_t(c)] = image.rgba[4 * i + std::size_t(c)];
  return out;
}

}  // namespace

void bind_pictures(py::module_& m) {
  m.def("demos", &demo_list);
  m.def("render", &render_demo);
  m.attr("has_renderer") = true;
}

}  // namespace qv::python
#else
namespace qv::python {
void bind_pictures(py::module_& m) { m.attr("has_renderer") = false; }
}  // namespace qv::python
#endif
