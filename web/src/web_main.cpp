// The web page's module: every demo of quatviz::demos driven through a DemoSession (parameters,
// timeline, cameras) and drawn by quatviz::gl's renderer on the page's WebGL 2 canvas. The page
// (site/app.js) calls these C entry points through emscripten's ccall; text comes back as JSON
// or plain UTF-8 in one buffer that stays valid until the next call. Every entry point that can
// fail returns 0 and leaves the reason in qv_error(), so a bad URL parameter reaches the page as
// a message, never as an abort.

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "quatviz/demos/demo.hpp"
#include "quatviz/demos/session.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/scene/json.hpp"

namespace {

struct App {
  std::optional<qv::demos::DemoSession> session;
  std::optional<qv::gl::Renderer> renderer;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
  int samples = 1;    // the renderer's MSAA samples per frame
  std::string text;   // the last text returned
  std::string error;  // the last failure's message
};

App& app() {
  static App a;
  return a;
}

const char* give(std::string s) {
  app().text = std::move(s);
  return app().text.c_str();
}

// Runs f, turning an exception into a 0 return with its message kept for qv_error().
template <class F>
int guarded(F&& f) {
  try {
    f();
    app().error.clear();
    return 1;
  } catch (const std::exception& e) {
    app().error = e.what();
    return 0;
  }
}

qv::demos::DemoSession& session() {
  if (!app().session) throw qv::Error("no demo is selected");
  return *app().session;
}

// The panel of the shown figure under pixel (x, y) of a width × height canvas.
std::size_t panel_at(const qv::Figure& shown, float x, float y, float width, float height) {
  for (std::size_t i = 0; i < shown.panels.size(); ++i) {
    const qv::Rect& r = shown.panels[i].viewport;
    if (x >= r.x * width && x < (r.x + r.width) * width && y >= r.y * height && y < (r.y + r.height) * height) return i;
  }
  return 0;
}

}  // namespace

extern "C" {

/// Every demo as JSON: name, title, caption, section, duration, gallery time and its parameters
/// (name, kind, help, range, choices, the default as text).
EMSCRIPTEN_KEEPALIVE const char* qv_demos() {
  std::string out = "[";
  bool first_demo = true;
  for (const qv::demos::Demo& d : qv::demos::all_demos()) {
    if (!first_demo) out += ",";
    first_demo = false;
    out += "{\"name\":" + qv::json::quoted(d.name) + ",\"title\":" + qv::json::quoted(d.title) + ",\"caption\":" +
           qv::json::quoted(d.caption) + ",\"section\":" + qv::json::quoted(d.section) + ",\"duration\":" + qv::json::number(d.duration) +
           ",\"gallery_time\":" + qv::json::number(d.gallery_time) + ",\"params\":[";
    const qv::demos::Params defaults = d.default_params();
    bool first = true;
    for (const qv::demos::ParamSpec& s : d.params) {
      if (!first) out += ",";
      first = false;
      out += "{\"name\":" + qv::json::quoted(s.name) + ",\"kind\":" + qv::json::quoted(qv::demos::to_string(s.kind)) +
             ",\"help\":" + qv::json::quoted(s.help) + ",\"min\":" + qv::json::number(s.min) + ",\"max\":" + qv::json::number(s.max) +
             ",\"default\":" + qv::json::quoted(defaults.text(s.name)) + ",\"choices\":[";
      for (std::size_t i = 0; i < s.choices.size(); ++i) out += (i ? "," : "") + qv::json::quoted(s.choices[i]);
      out += "]}";
    }
    out += "]}";
  }
  return give(out + "]");
}

/// The reason the last call that returned 0 failed.
EMSCRIPTEN_KEEPALIVE const char* qv_error() { return app().error.c_str(); }

/// Makes the WebGL 2 context on the canvas `selector` and the renderer, with the baked glyph
/// atlas at `font` in the module's file system. The context has no multisampling of its own:
/// qv_set_samples chooses the renderer's, once the page knows what draws (one context, so no
/// second one is made to ask).
EMSCRIPTEN_KEEPALIVE int qv_start(const char* selector, const char* font) {
  return guarded([&] {
    // The page may have made the canvas' context already, with these same attributes
    // (kContextAttributes in site/app.js), while the module loaded; it is then the one returned.
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.antialias = false;
    attributes.preserveDrawingBuffer = true;  // the screenshot button and the tests read the canvas
    attributes.alpha = false;
    // The renderer needs nothing beyond WebGL 2 itself; enabling every extension the browser
    // offers (emscripten's default) costs a round trip to the GPU process each, 100-150 ms.
    attributes.enableExtensionsByDefault = false;
    app().context = emscripten_webgl_create_context(selector, &attributes);
    if (app().context <= 0) throw qv::Error("this browser gives no WebGL 2 context");
    // A context the page made first is returned whatever is asked here: its attributes must be
    // these (the depth buffer, the canvas kept for reading, no multisampling of its own).
    EmscriptenWebGLContextAttributes got;
    emscripten_webgl_get_context_attributes(app().context, &got);
    for (const auto& [name, wanted, actual] :
         {std::tuple{"alpha", attributes.alpha, got.alpha}, std::tuple{"depth", attributes.depth, got.depth},
          std::tuple{"antialias", attributes.antialias, got.antialias},
          std::tuple{"preserveDrawingBuffer", attributes.preserveDrawingBuffer, got.preserveDrawingBuffer}})
      if (bool(wanted) != bool(actual))
        throw qv::Error(std::string("the canvas' WebGL context has ") + name + " " + (actual ? "true" : "false") +
                        ", the renderer needs " + (wanted ? "true" : "false") +
                        " (kContextAttributes in app.js must match qv_start's)");
    emscripten_webgl_make_context_current(app().context);
    qv::gl::RendererOptions options;
    options.font = font;
    options.defer_shader_checks = true;
    app().renderer.emplace(options);
  });
}

/// Selects a demo at its defaults, its gallery time and its own cameras.
EMSCRIPTEN_KEEPALIVE int qv_select(const char* name) {
  return guarded([&] {
    const qv::demos::Demo& d = qv::demos::find_demo(name);
    if (app().session) app().session->select_demo(d);
    else app().session.emplace(d);
  });
}

/// Sets one parameter from text (as `--set NAME=VALUE` reads it).
EMSCRIPTEN_KEEPALIVE int qv_set(const char* name, const char* value) {
  return guarded([&] {
    session().params().set_text(name, value);
    // A scene the demo refuses keeps the last good one; the page reports the refusal.
    session().scene();
    if (!session().scene_error().empty()) throw qv::Error(session().scene_error());
  });
}

/// The current parameter values as a JSON object of texts.
EMSCRIPTEN_KEEPALIVE const char* qv_values() {
  std::string out = "{";
  if (app().session) {
    bool first = true;
    for (const auto& s : session().params().specs()) {
      out += (first ? "" : ",") + qv::json::quoted(s.name) + ":" + qv::json::quoted(session().params().text(s.name));
      first = false;
    }
  }
  return give(out + "}");
}

/// Sets the time (clamped to the demo's loop); returns it.
EMSCRIPTEN_KEEPALIVE double qv_set_time(double t) {
  if (!app().session || !std::isfinite(t)) return 0;
  session().set_time(t);
  return session().time;
}

EMSCRIPTEN_KEEPALIVE double qv_time() { return app().session ? session().time : 0; }

/// A camera from `render --camera` text ("PANEL=EX,EY,EZ,...").
EMSCRIPTEN_KEEPALIVE int qv_set_camera(const char* spec) {
  return guarded([&] {
    const auto [panel, camera] = qv::demos::parse_camera_spec(spec);
    session().set_camera(session().scene(), panel, camera);
  });
}

/// The changed panels' cameras, one `render --camera` text a line.
EMSCRIPTEN_KEEPALIVE const char* qv_cameras() {
  std::string out;
  if (app().session)
    for (const std::string& c : session().camera_specs()) out += c + "\n";
  return give(out);
}

/// A drag or a wheel step at canvas pixel (x, y) of a width × height canvas: kind 0 orbits, 1
/// pans, 2 zooms by dy steps; 3 resets every panel's camera.
EMSCRIPTEN_KEEPALIVE int qv_pointer(int kind, float x, float y, float dx, float dy, float width, float height) {
  return guarded([&] {
    qv::demos::DemoSession& s = session();
    if (kind == 3) return s.reset_view();
    const qv::Figure& base = s.scene();
    const std::size_t panel = panel_at(s.shown(), x, y, width, height);
    const qv::Rect& r = base.panels[panel].viewport;
    const float pw = r.width * width, ph = r.height * height;
    if (kind == 0) s.orbit(base, panel, dx, dy, ph);
    else if (kind == 1) s.pan(base, panel, dx, dy, pw, ph);
    else if (kind == 2) s.zoom(base, panel, dy);
  });
}

/// The keyframe list of a demo that has one, as JSON: {"selected": i, "keys": [[t, w, x, y, z], ...]};
/// null for a demo without keys.
EMSCRIPTEN_KEEPALIVE const char* qv_keys() {
  if (!app().session || !session().has_keys()) return give("null");
  std::string out = "{\"selected\":" + std::to_string(session().selected_key) + ",\"keys\":[";
  const qv::demos::KeyList& keys = session().keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto& k = keys[i];
    out += (i ? ",[" : "[") + qv::json::number(k.time) + "," + qv::json::number(k.q.w) + "," + qv::json::number(k.q.x) + "," +
           qv::json::number(k.q.y) + "," + qv::json::number(k.q.z) + "]";
  }
  return give(out + "]}");
}

/// Edits the keyframe list: op 0 selects key `index`, 1 adds a key after the selected one, 2
/// deletes key `index`, 3 moves key `index`'s orientation to place `to`.
EMSCRIPTEN_KEEPALIVE int qv_key(int op, int index, int to) {
  return guarded([&] {
    qv::demos::DemoSession& s = session();
    if (!s.has_keys()) throw qv::Error(s.demo().name + " has no keyframes");
    const std::size_t n = s.keys().size();
    if (op != 1 && (index < 0 || std::size_t(index) >= n))
      throw qv::Error("key " + std::to_string(index + 1) + " does not exist (there are " + std::to_string(n) + ")");
    if (op == 0) s.selected_key = std::size_t(index);
    else if (op == 1) s.add_key();
    else if (op == 2) s.delete_key(std::size_t(index));
    else if (op == 3) {
      if (to < 0 || std::size_t(to) >= n) throw qv::Error("no place " + std::to_string(to + 1) + " to move the key to");
      s.move_key(std::size_t(index), std::size_t(to));
    }
  });
}

/// Turns key `index` by a virtual-trackball drag of (dx, dy) pixels at canvas pixel (x, y).
EMSCRIPTEN_KEEPALIVE int qv_drag_key(int index, float x, float y, float dx, float dy, float width, float height) {
  return guarded([&] {
    qv::demos::DemoSession& s = session();
    const qv::Figure& base = s.scene();
    const std::size_t panel = panel_at(s.shown(), x, y, width, height);
    s.drag_key(base, panel, std::size_t(std::max(index, 0)), dx, dy, base.panels[panel].viewport.height * height);
  });
}

/// The MSAA samples each frame is drawn with (1: none, as on a software WebGL, where they would
/// cost a third to a half of the frame rate).
EMSCRIPTEN_KEEPALIVE void qv_set_samples(int samples) { app().samples = std::max(1, samples); }

/// Draws the demo now into the canvas' width × height drawing buffer.
EMSCRIPTEN_KEEPALIVE int qv_draw(int width, int height) {
  return guarded([&] {
    if (!app().renderer) throw qv::Error("the renderer has not started");
    emscripten_webgl_make_context_current(app().context);
    app().renderer->draw_multisampled(session().shown(), width, height, app().samples);
  });
}

/// The `quatviz render` command line that draws the same picture at width × height.
EMSCRIPTEN_KEEPALIVE const char* qv_render_command(int width, int height) {
  if (!app().session) return give("");
  return give(session().render_command(width, height, session().demo().name + ".png"));
}

}  // extern "C"
