// quatviz view: every demo of the notes live in a window: its parameters as widgets, the camera
// under the mouse, a timeline, a keyframe editor for the spline demos, screenshots, scripts.

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "demo_args.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/platform/window.hpp"
#include "quatviz/demos/session.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kHelp =
    R"(Opens the demo (default s3-projection, the 4D unit vector projection) in a window: its parameters
as widgets, the camera on the mouse (left drag orbits, right drag pans, the wheel zooms), a
timeline (space plays and pauses), a keyframe editor for the demos with keyframes, screenshots.
Without a display it says so and exits with status 2: use 'quatviz render' or 'quatviz gallery'.)";
constexpr const char* kExamples = R"(examples:
  quatviz view keyframe-animation --set scheme=squad --set compare=catmull-rom
  quatviz view growing-quaternion --set theta=pi --screenshot growing.png --frames 3)";

struct ViewOptions {
  std::string demo, keys, size = "1280x800", screenshot, script;
  std::vector<std::string> sets;
  std::optional<long> samples, frames;
  std::optional<double> time;
  bool benchmark = false, print_params = false, widgets = false;
};

constexpr float kSidebar = 360;  // pixels
constexpr float kTimeline = 64;

// The panel under a point of the window (fractions of it) when the figure is placed in `area`.
std::optional<std::size_t> panel_at(const Figure& f, Rect area, float x, float y) {
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const Rect& r = f.panels[i].viewport;
    const float rx = area.x + r.x * area.width, ry = area.y + r.y * area.height;
    if (x >= rx && x < rx + r.width * area.width && y >= ry && y < ry + r.height * area.height) return i;
  }
  return std::nullopt;
}

class Viewer {
 public:
  Viewer(platform::Window& window, demos::DemoSession& session, bool show_ui, bool capture_widgets = false)
      : window_(window), session_(session), show_ui_(show_ui), capture_widgets_(capture_widgets) {}

  // One frame: input, timeline, scene, widgets. With `capture`, the scene alone is drawn over the
  // whole window and returned.
  std::optional<gl::Image> frame(double dt, bool capture = false) {
    const int fw = window_.framebuffer_width(), fh = window_.framebuffer_height();
    const bool ui = show_ui_ && (!capture || capture_widgets_);
    const Rect area =
        ui ? Rect{kSidebar / float(fw), 0, 1 - kSidebar / float(fw), 1 - kTimeline / float(fh)} : Rect{0, 0, 1, 1};
    if (window_.key_pressed(GLFW_KEY_SPACE) && !ImGui::GetIO().WantCaptureKeyboard)
      session_.playing = !session_.playing;
    session_.advance(dt);
    handle_mouse(session_.scene(), area, fw, fh);
    renderer_.draw(session_.shown(area), fw, fh);
    std::optional<gl::Image> image;
    if (capture && !capture_widgets_) image = window_.read_back_buffer();
    window_.begin_gui_frame();
    if (ui) widgets(session_.scene(), fw, fh);
    window_.render_gui();
    if (capture && capture_widgets_) image = window_.read_back_buffer();
    if (capture_requested_) {
      capture_requested_ = false;
      save_screenshot();
    }
    window_.swap();
    return image;
  }

 private:
  void handle_mouse(const Figure& base, Rect area, int fw, int fh) {
    const platform::InputState in = window_.input();
    const float x = float(in.cursor_x) / float(fw), y = float(in.cursor_y) / float(fh);
    const bool down = in.left || in.right || in.middle;
    if (!down) {
      dragging_ = false;
    } else if (!dragging_ && !window_.gui_wants_mouse()) {
      // A drag starts on a panel and stays with it.
      const auto p = panel_at(base, area, x, y);
      if (p) {
        dragging_ = true;
        drag_panel_ = *p;
        last_x_ = in.cursor_x;
        last_y_ = in.cursor_y;
      }
    }
    if (dragging_) {
      const float dx = float(in.cursor_x - last_x_), dy = float(in.cursor_y - last_y_);
      last_x_ = in.cursor_x;
      last_y_ = in.cursor_y;
      const float ph = base.panels[drag_panel_].viewport.height * area.height * float(fh);
      const float pw = base.panels[drag_panel_].viewport.width * area.width * float(fw);
      if (in.left && turn_key_ && session_.has_keys() && find_mesh(base.panels[drag_panel_], "object"))
        session_.drag_key(session_.shown(area), drag_panel_, session_.selected_key, dx, dy, ph);
      else if (in.left)
        session_.orbit(base, drag_panel_, dx, dy, ph);
      else
        session_.pan(base, drag_panel_, dx, dy, pw, ph);
    }
    if (in.scroll != 0 && !window_.gui_wants_mouse())
      if (const auto p = panel_at(base, area, x, y)) session_.zoom(base, *p, float(in.scroll));
  }

  void help_for(const std::string& text) {
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s", text.c_str());
      help_line_ = text;
    }
  }

  void param_widgets() {
    demos::Params& params = session_.params();
    for (const demos::ParamSpec& s : params.specs()) {
      ImGui::PushID(s.name.c_str());
      switch (s.kind) {
        case demos::ParamKind::kNumber: {
          double v = params.number(s.name);
          if (ImGui::SliderScalar(s.name.c_str(), ImGuiDataType_Double, &v, &s.min, &s.max, "%.3f"))
            params.set(s.name, std::clamp(v, s.min, s.max));
          break;
        }
        case demos::ParamKind::kInteger: {
          int v = int(params.integer(s.name));
          if (ImGui::SliderInt(s.name.c_str(), &v, int(s.min), int(s.max))) params.set(s.name, long(v));
          break;
        }
        case demos::ParamKind::kToggle: {
          bool v = params.toggle(s.name);
          if (ImGui::Checkbox(s.name.c_str(), &v)) params.set(s.name, v);
          break;
        }
        case demos::ParamKind::kChoice: {
          const std::string& current = params.choice(s.name);
          if (ImGui::BeginCombo(s.name.c_str(), current.c_str())) {
            for (const std::string& c : s.choices)
              if (ImGui::Selectable(c.c_str(), c == current)) params.set(s.name, c);
            ImGui::EndCombo();
          }
          break;
        }
        case demos::ParamKind::kColor: {
          Rgba c = params.color(s.name);
          if (ImGui::ColorEdit4(s.name.c_str(), c.data())) params.set(s.name, c);
          break;
        }
        case demos::ParamKind::kKeys:
          ImGui::Text("%s: %zu keys (editor below)", s.name.c_str(), params.keys(s.name).size());
          break;
      }
      help_for(s.help);
      ImGui::PopID();
    }
  }

  void camera_widgets(const Figure& base) {
    if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
    camera_panel_ = std::min(camera_panel_, base.panels.size() - 1);
    if (ImGui::BeginCombo("panel", base.panels[camera_panel_].title.c_str())) {
      for (std::size_t i = 0; i < base.panels.size(); ++i)
        if (ImGui::Selectable((std::to_string(i + 1) + ": " + base.panels[i].title).c_str(), i == camera_panel_))
          camera_panel_ = i;
      ImGui::EndCombo();
    }
    const bool ortho = session_.shown().panels[camera_panel_].camera.lens == Lens::kOrthographic;
    if (ImGui::RadioButton("perspective", !ortho)) session_.set_lens(base, camera_panel_, Lens::kPerspective);
    ImGui::SameLine();
    if (ImGui::RadioButton("orthographic", ortho)) session_.set_lens(base, camera_panel_, Lens::kOrthographic);
    const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (int k = 0; k < 6; ++k) {
      if (k) ImGui::SameLine();
      if (ImGui::Button(axes[k])) session_.look_along(base, camera_panel_, k / 2, k % 2 == 1);
    }
    help_for("look at the panel along an axis (from its + or - side)");
    if (ImGui::Button("reset this view")) session_.reset_view(camera_panel_);
    ImGui::SameLine();
    if (ImGui::Button("reset all")) session_.reset_view();
  }

  void key_widgets() {
    if (!session_.has_keys() || !ImGui::CollapsingHeader("Keyframes", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const demos::KeyList keys = session_.keys();
    std::size_t& sel = session_.selected_key;
    sel = std::min(sel, keys.size() - 1);
    if (ImGui::BeginListBox("##keys", ImVec2(-1, 6 * ImGui::GetTextLineHeightWithSpacing()))) {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        char row[160];
        std::snprintf(row, sizeof row, "%2zu  t=%6.2f  (%.3f, %.3f, %.3f, %.3f)", i + 1, keys[i].time, keys[i].q.w,
                      keys[i].q.x, keys[i].q.y, keys[i].q.z);
        if (ImGui::Selectable(row, i == sel)) sel = i;
      }
      ImGui::EndListBox();
    }
    try {
      if (ImGui::Button("add")) session_.add_key();
      ImGui::SameLine();
      if (ImGui::Button("delete")) session_.delete_key(sel);
      ImGui::SameLine();
      if (ImGui::Button("up") && sel > 0) session_.move_key(sel, sel - 1);
      ImGui::SameLine();
      if (ImGui::Button("down") && sel + 1 < keys.size()) session_.move_key(sel, sel + 1);
      double t = keys[sel].time;
      if (ImGui::InputDouble("time", &t, 0.1, 1.0, "%.3f")) session_.set_key_time(sel, t);
      // Axis-angle and Euler angles of the selected key, edited live.
      // Angles shown in degrees or radians, as the checkbox says; stored in radians.
      ImGui::Checkbox("degrees", &angles_in_degrees_);
      help_for("show the key's angles in degrees (off: radians)");
      const float unit = angles_in_degrees_ ? 180 / std::numbers::pi_v<float> : 1.0f;
      const char* format = angles_in_degrees_ ? "%.1f deg" : "%.3f rad";
      const AxisAngle<double> aa = to_axis_angle(keys[sel].q);
      float axis[3] = {float(aa.axis[0]), float(aa.axis[1]), float(aa.axis[2])};
      float angle = float(aa.angle) * unit;
      // Three components share a row: drag fields (no grab handle over the digits), clamped as
      // the sliders were; Ctrl+click types a value.
      bool changed = ImGui::DragFloat3("axis", axis, 0.005f, -1, 1, "%.3f", ImGuiSliderFlags_AlwaysClamp);
      changed |= ImGui::SliderFloat(angles_in_degrees_ ? "angle (deg)" : "angle (rad)", &angle, 0,
                                    2 * std::numbers::pi_v<float> * unit, format);
      const Vec3<double> a{{axis[0], axis[1], axis[2]}};
      if (changed && norm(a) > 1e-6) session_.set_key(sel, from_axis_angle(normalized(a), double(angle / unit)));
      const EulerSequence zyx = EulerSequence::parse("ZYX");
      const EulerAngles<double> e = to_euler(session_.keys()[sel].q, zyx);
      float euler[3] = {float(e.angles[0]) * unit, float(e.angles[1]) * unit, float(e.angles[2]) * unit};
      // The unit goes in each field (the name alone fits beside three fields).
      if (ImGui::DragFloat3("yaw pitch roll", euler, 0.005f * unit, -std::numbers::pi_v<float> * unit,
                            std::numbers::pi_v<float> * unit, angles_in_degrees_ ? "%.1f\u00B0" : "%.3f rad",
                            ImGuiSliderFlags_AlwaysClamp))
        session_.set_key(sel, from_euler(zyx, Vec3<double>{{euler[0] / unit, euler[1] / unit, euler[2] / unit}}));
      help_for(angles_in_degrees_ ? "ZYX Euler angles of the key (degrees)" : "ZYX Euler angles of the key (radians)");
      ImGui::Checkbox("drag the object to turn this key", &turn_key_);
      help_for("a virtual trackball: left-drag in the panel with the object turns the selected key");
      ImGui::InputText("file", key_path_, sizeof key_path_);
      if (ImGui::Button("save")) {
        save_keyframes(session_.keys(), key_path_);
        status_ = std::string("saved ") + key_path_;
      }
      ImGui::SameLine();
      if (ImGui::Button("load")) {
        load_keyframes(session_.params(), key_path_);
        status_ = std::string("loaded ") + key_path_;
      }
    } catch (const Error& e) {
      status_ = e.what();
    }
  }

  void widgets(const Figure& base, int fw, int fh) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kSidebar, float(fh)));
    ImGui::Begin("QuatViz", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::BeginCombo("demo", session_.demo().name.c_str())) {
      for (const demos::Demo& d : demos::all_demos())
        if (ImGui::Selectable(d.name.c_str(), &d == &session_.demo())) session_.select_demo(d);
      ImGui::EndCombo();
    }
    ImGui::TextWrapped("%s", session_.demo().title.c_str());
    // The section in the dimmed colour, wrapped like the lines around it (TextDisabled does not wrap).
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", session_.demo().section.c_str());
    ImGui::PopStyleColor();
    ImGui::TextWrapped("%s", session_.demo().caption.c_str());
    if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) param_widgets();
    camera_widgets(base);
    key_widgets();
    ImGui::Separator();
    if (ImGui::Button("screenshot")) capture_requested_ = true;
    help_for("save the scene (without the widgets) as a PNG in the current folder");
    ImGui::TextWrapped("%s", help_line_.c_str());
    if (!session_.scene_error().empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.1f, 0.1f, 1));
      ImGui::TextWrapped("%s", session_.scene_error().c_str());
      ImGui::PopStyleColor();
    }
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
    ImGui::Text("%.0f fps", ImGui::GetIO().Framerate);
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(kSidebar, float(fh) - kTimeline));
    ImGui::SetNextWindowSize(ImVec2(float(fw) - kSidebar, kTimeline));
    ImGui::Begin("timeline", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar);
    const double duration = session_.demo().duration;
    if (duration > 0) {
      if (ImGui::Button(session_.playing ? "pause" : "play")) session_.playing = !session_.playing;
      ImGui::SameLine();
      ImGui::SetNextItemWidth(float(fw) - kSidebar - 420);
      double t = session_.time;
      const double zero = 0;
      if (ImGui::SliderScalar("time", ImGuiDataType_Double, &t, &zero, &duration, "%.2f s")) session_.set_time(t);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(120);
      float speed = float(session_.speed);
      if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.1fx")) session_.speed = speed;
      ImGui::SameLine();
      ImGui::Checkbox("loop", &session_.loop);
    } else {
      ImGui::TextDisabled("this demo does not move");
    }
    ImGui::End();
  }

  void save_screenshot() {
    const fs::path path = "quatviz-" + session_.demo().name + "-" + std::to_string(++screenshots_) + ".png";
    // The scene alone, over the whole window, as `render` would draw it.
    renderer_.draw(session_.shown(), window_.framebuffer_width(), window_.framebuffer_height());
    gl::write_png(path, window_.read_back_buffer());
    // Beside it, the command that renders the same picture headless.
    fs::path command = path;
    command.replace_extension(".sh");
    OutputFile file(command.string());
    const std::string line =
        session_.render_command(window_.framebuffer_width(), window_.framebuffer_height(), path.string()) + "\n";
    std::fputs(line.c_str(), file.get());
    file.commit();
    status_ = "saved " + fs::absolute(path).string() + " and the render command " + command.string();
  }

  platform::Window& window_;
  demos::DemoSession& session_;
  gl::Renderer renderer_;
  bool show_ui_, capture_widgets_;
  bool dragging_ = false, turn_key_ = false, capture_requested_ = false, angles_in_degrees_ = true;
  std::size_t drag_panel_ = 0, camera_panel_ = 0;
  double last_x_ = 0, last_y_ = 0;
  std::string help_line_, status_;
  char key_path_[512] = "keys.csv";
  int screenshots_ = 0;
};

// Runs `frames` frames at a fixed step (scripts and screenshots are repeatable).
std::optional<gl::Image> run_frames(platform::Window& window, Viewer& viewer, int frames, bool capture_last) {
  std::optional<gl::Image> image;
  for (int i = 0; i < frames; ++i) {
    if (!window.poll()) break;
    image = viewer.frame(1.0 / 60.0, capture_last && i == frames - 1);
  }
  return image;
}

// Frames per second of each demo with the widgets shown and no vsync, in one window.
void benchmark(const std::vector<const demos::Demo*>& which, const demos::Params* first_params, Size size, int frames,
               int samples, bool samples_given) {
  platform::WindowOptions options;
  options.title = "QuatViz benchmark";
  options.width = size.width;
  options.height = size.height;
  options.vsync = false;
  options.samples = samples;
  auto window_ptr = std::make_unique<platform::Window>(options);
  if (!samples_given && window_ptr->software_renderer()) {
    window_ptr.reset();
    options.samples = samples = 0;
    window_ptr = std::make_unique<platform::Window>(options);
  }
  platform::Window& window = *window_ptr;
  demos::DemoSession session(*which.front());
  Viewer viewer(window, session, true);
  std::printf("%-20s %9s %9s  (%dx%d, %d MSAA samples, widgets shown, no vsync, %d frames)\n", "demo", "fps",
              "ms/frame", size.width, size.height, samples, frames);
  for (const demos::Demo* d : which) {
    session.select_demo(*d);
    if (first_params && d == which.front()) session.params() = *first_params;
    session.playing = d->duration > 0;
    run_frames(window, viewer, 10, false);  // warm up: shaders, first uploads
    const auto t0 = Clock::now();
    for (int i = 0; i < frames && window.poll(); ++i) viewer.frame(1.0 / 60.0);
    const double fps = frames / std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("%-20s %9.1f %9.2f\n", d->name.c_str(), fps, 1000.0 / fps);
    std::fflush(stdout);
  }
}

int view(const ViewOptions& o, bool parse_only) {
  const bool named = !o.demo.empty();
  const demos::Demo& demo = demos::find_demo(named ? std::string_view(o.demo) : std::string_view("s3-projection"));
  const demos::Params params = demo_params(demo, o.sets, o.keys);
  const Size size = parse_size(o.size, 64);
  // MSAA by default, except in an interactive window on a software renderer, where it would
  // halve the frame rate (lines and spheres antialias their own edges without it).
  const bool samples_given = o.samples.has_value();
  const int samples = int(o.samples.value_or(4));
  const int frames = int(o.frames.value_or(o.benchmark ? 240 : 1));
  std::vector<std::string> script;
  if (!o.script.empty()) {
    std::ifstream in{o.script};
    if (!in) throw Error(o.script + ": cannot open the script");
    for (std::string line; std::getline(in, line);) script.push_back(line);
  }
  if (!o.screenshot.empty()) {
    const fs::path out{o.screenshot};
    const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    if (out.extension() != ".png" || !fs::is_directory(dir))
      throw Error("--screenshot " + out.string() + ": needs a .png in an existing folder");
  }
  if (parse_only) return 0;

  if (!platform::display_available()) {
    std::fprintf(stderr,
                 "quatviz view: no display to open a window on; use 'quatviz render %s --out FILE.png' or "
                 "'quatviz gallery --out DIR' instead\n",
                 demo.name.c_str());
    return 2;
  }

  if (o.benchmark) {
    std::vector<const demos::Demo*> which;
    if (named) {
      which.push_back(&demo);
    } else {
      for (const demos::Demo& d : demos::all_demos()) which.push_back(&d);
    }
    benchmark(which, named ? &params : nullptr, size, frames, samples, samples_given);
    return 0;
  }

  platform::WindowOptions options;
  options.title = "QuatViz: " + demo.title;
  options.samples = samples;
  options.width = size.width;
  options.height = size.height;
  const bool scripted = !o.screenshot.empty() || !o.script.empty();
  auto window_ptr = std::make_unique<platform::Window>(options);
  if (!samples_given && !scripted && window_ptr->software_renderer()) {
    window_ptr.reset();
    options.samples = 0;
    window_ptr = std::make_unique<platform::Window>(options);
  }
  platform::Window& window = *window_ptr;
  demos::DemoSession session(demo);
  session.params() = params;
  if (o.time) session.set_time(*o.time);
  Viewer viewer(window, session, o.screenshot.empty() || o.widgets, o.widgets);

  int status = 0;
  if (!script.empty()) {
    const std::string& file = o.script;
    for (std::size_t i = 0; i < script.size(); ++i) {
      const demos::ScriptAction a = session.run_script_line(script[i], file + ":" + std::to_string(i + 1));
      if (a.kind == demos::ScriptAction::kFrames) run_frames(window, viewer, a.frames, false);
      if (a.kind == demos::ScriptAction::kScreenshot) {
        const auto image = run_frames(window, viewer, 1, true);
        if (image) gl::write_png(a.path, *image);
      }
    }
  }
  if (!o.screenshot.empty()) {
    const auto image = run_frames(window, viewer, frames, true);
    if (!image) throw Error("the window closed before the screenshot");
    gl::write_png(o.screenshot, *image);
  }
  if (!scripted) {
    auto last = Clock::now();
    while (window.poll()) {
      const auto now = Clock::now();
      viewer.frame(std::chrono::duration<double>(now - last).count());
      last = now;
    }
  }
  if (o.print_params) std::fputs(session.params_as_flags().c_str(), stdout);
  return status;
}

}  // namespace

Runner declare_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  describe(app, std::string(kHelp) + "\n\n" + kExamples);
  positional_option(app, "demo", o->demo, "the demo (default s3-projection; 'quatviz demos' lists them)", false);
  repeated_option(app, "--set", o->sets, "NAME=VALUE: a parameter of the demo (repeatable)");
  text_option(app, "--keys", o->keys, "keyframes for a demo that takes them: a CSV of t,w,x,y,z");
  number_option(app, "--time", o->time, "seconds into the demo's animation", 0);
  text_option(app, "--size", o->size, "the window's size in pixels, WxH");
  integer_option(app, "--samples", o->samples,
                 "the window's MSAA samples (default 4, but 0 in an interactive window on llvmpipe, where 4 halves "
                 "the frame rate)",
                 0, 16);
  text_option(app, "--screenshot", o->screenshot,
              "FILE.png: render --frames N frames in a real window, save the last (the scene, without the widgets), "
              "and exit");
  integer_option(app, "--frames", o->frames, "frames before the screenshot (default 1), or to benchmark (default 240)",
                 1, 100000);
  text_option(app, "--script", o->script, "run a script of viewer commands (docs/viewer.md), then exit");
  flag_option(app, "--widgets", o->widgets, "screenshots include the widgets");
  flag_option(app, "--print-params", o->print_params, "on exit, print the parameters as --set flags");
  flag_option(app, "--benchmark", o->benchmark,
              "frames per second with widgets and no vsync, over --frames N; without DEMO, every demo");
  return [o](bool parse_only) { return view(*o, parse_only); };
}

}  // namespace qv::app
