#include "quatviz/demos/session.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "quatviz/core/error.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv::demos {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The orbit camera that reproduces a look-at camera (+z up).
OrbitCamera orbit_from(const Camera& c) {
  OrbitCamera o;
  o.target = c.target;
  const Vec3<float> d = c.eye - c.target;
  o.distance = std::max(1e-3f, norm(d));
  o.azimuth = std::atan2(d[0], -d[1]);
  o.elevation = std::asin(std::clamp(d[2] / o.distance, -1.0f, 1.0f));
  o.lens = c.lens;
  o.fov_y = c.lens == Lens::kPerspective ? c.fov_y : 2 * std::atan(c.half_height / o.distance);
  return o;
}

// A plane figure: orthographic, looking along ±z.
bool is_flat(const Camera& c) {
  const Vec3<float> d = c.eye - c.target;
  return c.lens == Lens::kOrthographic && std::abs(d[0]) < 1e-4f && std::abs(d[1]) < 1e-4f;
}

double parse_number(std::string_view s, const std::string& where) { return parse_finite_number(s, where); }

std::size_t parse_index(std::string_view s, std::size_t count, const std::string& where) {
  const double v = parse_number(s, where);
  if (v != std::floor(v) || v < 1 || v > double(count))
    throw Error(where + ": key " + std::string(s) + " does not exist (keys are numbered 1 to " + std::to_string(count) +
                ")");
  return std::size_t(v) - 1;
}

}  // namespace

DemoSession::DemoSession(const demos::Demo& demo) : demo_(&demo), params_(demo.default_params()) {
  select_demo(demo);
}

void DemoSession::select_demo(const demos::Demo& demo) {
  demo_ = &demo;
  params_ = demo.default_params();
  time = demo.gallery_time;
  playing = false;
  views_.clear();
  keys_name_ = keyframe_param(params_);
  selected_key = 0;
}

void DemoSession::advance(double seconds) {
  if (!playing || demo_->duration <= 0) return;
  double t = time + seconds * speed;
  if (loop) {
    t = std::fmod(t, demo_->duration);
    if (t < 0) t += demo_->duration;
  } else if (t >= demo_->duration || t <= 0) {
    t = std::clamp(t, 0.0, demo_->duration);
    playing = false;
  }
  time = t;
}

void DemoSession::set_time(double t) { time = demo_->duration > 0 ? std::clamp(t, 0.0, demo_->duration) : 0.0; }

const Figure& DemoSession::scene() {
  if (!scene_ || scene_demo_ != demo_ || scene_time_ != time || !scene_params_ || !(*scene_params_ == params_)) {
    try {
      Figure built = demos::build_scene(*demo_, params_, time);
      scene_ = std::move(built);
      scene_error_.clear();
    } catch (const Error& e) {
      // The first build of a demo has no previous picture to keep.
      if (!scene_ || scene_demo_ != demo_) throw;
      scene_error_ = e.what();
    }
    scene_demo_ = demo_;
    scene_time_ = time;
    scene_params_ = params_;
    shown_stale_ = true;
  }
  return *scene_;
}

const Figure& DemoSession::shown(Rect area) {
  const Figure& base = scene();
  if (shown_stale_ || !shown_ || shown_->panels.size() != base.panels.size()) {
    shown_ = base;
    shown_stale_ = false;
  }
  for (std::size_t i = 0; i < base.panels.size(); ++i) {
    const Panel& from = base.panels[i];
    Panel& to = shown_->panels[i];
    to.camera = i < views_.size() && views_[i].changed
                    ? (views_[i].flat ? views_[i].plane : views_[i].orbit.to_camera())
                    : from.camera;
    to.viewport = {area.x + from.viewport.x * area.width, area.y + from.viewport.y * area.height,
                   from.viewport.width * area.width, from.viewport.height * area.height};
  }
  return *shown_;
}

Figure DemoSession::figure() const {
  Figure f = demos::build_scene(*demo_, params_, time);
  for (std::size_t i = 0; i < f.panels.size() && i < views_.size(); ++i) {
    if (!views_[i].changed) continue;
    f.panels[i].camera = views_[i].flat ? views_[i].plane : views_[i].orbit.to_camera();
  }
  return f;
}

PanelView& DemoSession::view_for(const Figure& base, std::size_t panel) {
  if (panel >= base.panels.size()) throw Error("panel " + std::to_string(panel + 1) + " does not exist");
  if (views_.size() < base.panels.size()) views_.resize(base.panels.size());
  PanelView& v = views_[panel];
  if (!v.changed) {
    const Camera& c = base.panels[panel].camera;
    v.flat = is_flat(c);
    v.plane = c;
    v.orbit = orbit_from(c);
    v.changed = true;
  }
  return v;
}

void DemoSession::set_camera(const Figure& base, std::size_t panel, const Camera& camera) {
  PanelView& v = view_for(base, panel);
  if (v.flat) v.plane = camera;
  else v.orbit = orbit_from(camera);
}

void DemoSession::orbit(const Figure& base, std::size_t panel, float dx, float dy, float height) {
  PanelView& v = view_for(base, panel);
  if (v.flat) return;  // a plane figure does not turn
  const float per_pixel = kPi / std::max(1.0f, height);
  v.orbit.azimuth -= dx * per_pixel;
  v.orbit.elevation = std::clamp(v.orbit.elevation + dy * per_pixel, -kPi / 2 + 1e-3f, kPi / 2 - 1e-3f);
}

void DemoSession::pan(const Figure& base, std::size_t panel, float dx, float dy, float width, float height) {
  PanelView& v = view_for(base, panel);
  const Camera c = v.flat ? v.plane : v.orbit.to_camera();
  const float half = c.lens == Lens::kOrthographic ? c.half_height : norm(c.eye - c.target) * std::tan(c.fov_y / 2);
  const float per_pixel = 2 * half / std::max(1.0f, std::min(width, height));
  const Vec3<float> forward = normalized(c.target - c.eye);
  Vec3<float> right = cross(forward, c.up);
  right = norm(right) > 1e-6f ? normalized(right) : Vec3<float>{{1, 0, 0}};
  const Vec3<float> up = cross(right, forward);
  const Vec3<float> shift = right * (-dx * per_pixel) + up * (dy * per_pixel);
  if (v.flat) {
    v.plane.eye = v.plane.eye + shift;
    v.plane.target = v.plane.target + shift;
  } else {
    v.orbit.target = v.orbit.target + shift;
  }
}

void DemoSession::zoom(const Figure& base, std::size_t panel, float steps) {
  PanelView& v = view_for(base, panel);
  const float factor = std::pow(0.9f, steps);
  if (v.flat)
    v.plane.half_height = std::clamp(v.plane.half_height * factor, 1e-3f, 1e3f);
  else
    v.orbit.distance = std::clamp(v.orbit.distance * factor, 1e-2f, 1e3f);
}

void DemoSession::set_lens(const Figure& base, std::size_t panel, Lens lens) {
  PanelView& v = view_for(base, panel);
  if (!v.flat) v.orbit.lens = lens;
}

void DemoSession::look_along(const Figure& base, std::size_t panel, int axis, bool negative) {
  PanelView& v = view_for(base, panel);
  if (v.flat) return;
  const float limit = kPi / 2 - 1e-3f;
  // The eye sits on the +axis side (negative: the −axis side) and looks back at the target.
  switch (axis) {
    case 0:
      v.orbit.azimuth = negative ? -kPi / 2 : kPi / 2, v.orbit.elevation = 0;
      break;
    case 1:
      v.orbit.azimuth = negative ? 0 : kPi, v.orbit.elevation = 0;
      break;
    default:
      v.orbit.azimuth = 0, v.orbit.elevation = negative ? -limit : limit;
      break;
  }
}

void DemoSession::reset_view(std::optional<std::size_t> panel) {
  if (!panel) {
    views_.clear();
  } else if (*panel < views_.size()) {
    views_[*panel] = PanelView{};
  }
}

const demos::KeyList& DemoSession::keys() const {
  if (!has_keys()) throw Error("demo " + demo_->name + " has no keyframes");
  return params_.keys(keys_name_);
}

void DemoSession::set_keys(demos::KeyList keys) {
  params_.set(keys_name_, std::move(keys));
  selected_key = std::min(selected_key, this->keys().size() - 1);
}

void DemoSession::add_key() {
  demos::KeyList k = keys();
  const std::size_t i = std::min(selected_key, k.size() - 1);
  demos::TimedKey added;
  if (i + 1 < k.size()) {
    added.time = (k[i].time + k[i + 1].time) / 2;
    added.q = slerp(k[i].q, k[i + 1].q, 0.5, QuatPath::kShortest);
  } else {
    added.time = k[i].time + 1;
    added.q = k[i].q;
  }
  k.insert(k.begin() + std::ptrdiff_t(i + 1), added);
  set_keys(std::move(k));
  selected_key = i + 1;
}

void DemoSession::delete_key(std::size_t index) {
  demos::KeyList k = keys();
  if (index >= k.size()) throw Error("key " + std::to_string(index + 1) + " does not exist");
  k.erase(k.begin() + std::ptrdiff_t(index));
  set_keys(std::move(k));  // the parameter's minimum count refuses too few, naming it
}

void DemoSession::move_key(std::size_t from, std::size_t to) {
  demos::KeyList k = keys();
  if (from >= k.size() || to >= k.size())
    throw Error("key " + std::to_string(std::max(from, to) + 1) + " does not exist");
  std::vector<Quat<double>> qs;
  for (const auto& key : k) qs.push_back(key.q);
  const Quat<double> moved = qs[from];
  qs.erase(qs.begin() + std::ptrdiff_t(from));
  qs.insert(qs.begin() + std::ptrdiff_t(to), moved);
  for (std::size_t i = 0; i < k.size(); ++i) k[i].q = qs[i];
  set_keys(std::move(k));
  selected_key = to;
}

void DemoSession::set_key(std::size_t index, const Quat<double>& q) {
  demos::KeyList k = keys();
  if (index >= k.size()) throw Error("key " + std::to_string(index + 1) + " does not exist");
  k[index].q = q;
  set_keys(std::move(k));
}

void DemoSession::set_key_time(std::size_t index, double t) {
  demos::KeyList k = keys();
  if (index >= k.size()) throw Error("key " + std::to_string(index + 1) + " does not exist");
  k[index].time = t;
  set_keys(std::move(k));
}

void DemoSession::drag_key(const Figure& base, std::size_t panel, std::size_t index, float dx, float dy,
                             float height) {
  if (panel >= base.panels.size()) throw Error("panel " + std::to_string(panel + 1) + " does not exist");
  const Camera& c = base.panels[panel].camera;
  const Vec3<float> forward = normalized(c.target - c.eye);
  Vec3<float> right = cross(forward, c.up);
  right = norm(right) > 1e-6f ? normalized(right) : Vec3<float>{{1, 0, 0}};
  const Vec3<float> up = cross(right, forward);
  const Vec3<float> axis = up * dx + right * dy;
  const float length = norm(axis);
  if (length <= 0) return;
  const double angle = double(length) * std::numbers::pi / std::max(1.0f, height);
  const Vec3<double> a{{axis[0] / length, axis[1] / length, axis[2] / length}};
  set_key(index, from_axis_angle(a, angle) * keys().at(index).q);
}

ScriptAction DemoSession::run_script_line(std::string_view line, const std::string& where) {
  std::vector<std::string> w;
  {
    std::istringstream in{std::string(line)};
    std::string word;
    while (in >> word) {
      if (word[0] == '#') break;
      w.push_back(word);
    }
  }
  ScriptAction action;
  if (w.empty()) return action;
  auto need = [&](std::size_t n, const char* usage) {
    if (w.size() != n) throw Error(where + ": '" + std::string(line) + "': expected " + usage);
  };
  try {
    const std::string& op = w[0];
    const Figure base = demos::build_scene(*demo_, params_, time);
    if (op == "demo") {
      need(2, "demo NAME");
      select_demo(demos::find_demo(w[1]));
    } else if (op == "set") {
      // The parser --set uses: NAME=VALUE, or NAME VALUE as two words.
      if (w.size() == 2 && w[1].find('=') != std::string::npos) {
        params_.assign(w[1]);
      } else {
        if (w.size() < 3) throw Error("expected set NAME VALUE or set NAME=VALUE");
        std::string value = w[2];
        for (std::size_t i = 3; i < w.size(); ++i) value += " " + w[i];
        params_.assign(w[1] + "=" + value);
      }
    } else if (op == "time") {
      need(2, "time SECONDS");
      set_time(parse_number(w[1], where));
    } else if (op == "play" || op == "pause") {
      need(1, op.c_str());
      playing = op == "play";
    } else if (op == "advance") {
      need(2, "advance SECONDS");
      const bool was = playing;
      playing = true;
      advance(parse_number(w[1], where));
      playing = was;
    } else if (op == "speed") {
      need(2, "speed FACTOR");
      speed = parse_number(w[1], where);
    } else if (op == "key") {
      if (w.size() < 2) throw Error("expected key add|delete|move|axis-angle|euler|time ...");
      const std::size_t n = keys().size();
      if (w[1] == "add") {
        need(2, "key add");
        add_key();
      } else if (w[1] == "select") {
        need(3, "key select I");
        selected_key = parse_index(w[2], n, where);
      } else if (w[1] == "delete") {
        need(3, "key delete I");
        delete_key(parse_index(w[2], n, where));
      } else if (w[1] == "move") {
        need(4, "key move I J");
        move_key(parse_index(w[2], n, where), parse_index(w[3], n, where));
      } else if (w[1] == "axis-angle") {
        need(7, "key axis-angle I X Y Z ANGLE");
        const Vec3<double> axis{{parse_number(w[3], where), parse_number(w[4], where), parse_number(w[5], where)}};
        if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) throw Error("the axis is zero");
        // from_axis_angle takes the direction of any non-zero axis, however short or long.
        set_key(parse_index(w[2], n, where), from_axis_angle(axis, parse_number(w[6], where)));
      } else if (w[1] == "euler") {
        need(7, "key euler I SEQUENCE A1 A2 A3");
        const EulerSequence seq = EulerSequence::parse(w[3]);
        set_key(parse_index(w[2], n, where),
                from_euler(seq, Vec3<double>{{parse_number(w[4], where), parse_number(w[5], where),
                                              parse_number(w[6], where)}}));
      } else if (w[1] == "time") {
        need(4, "key time I SECONDS");
        set_key_time(parse_index(w[2], n, where), parse_number(w[3], where));
      } else if (w[1] == "drag") {
        need(6, "key drag I PANEL DX DY");
        const std::size_t panel = std::size_t(parse_number(w[3], where)) - 1;
        drag_key(base, panel, parse_index(w[2], n, where), float(parse_number(w[4], where)),
                 float(parse_number(w[5], where)), 480);
      } else {
        throw Error("unknown key command '" + w[1] + "'");
      }
    } else if (op == "orbit" || op == "pan" || op == "zoom" || op == "lens" || op == "look" || op == "reset") {
      if (w.size() < 2) throw Error("expected " + op + " PANEL ...");
      const double p = parse_number(w[1], where);
      if (p < 1 || p > double(base.panels.size()) || p != std::floor(p))
        throw Error("panel " + w[1] + " does not exist (1 to " + std::to_string(base.panels.size()) + ")");
      const std::size_t panel = std::size_t(p) - 1;
      if (op == "orbit") {
        need(4, "orbit PANEL DX DY (pixels)");
        orbit(base, panel, float(parse_number(w[2], where)), float(parse_number(w[3], where)), 480);
      } else if (op == "pan") {
        need(4, "pan PANEL DX DY (pixels)");
        pan(base, panel, float(parse_number(w[2], where)), float(parse_number(w[3], where)), 480, 480);
      } else if (op == "zoom") {
        need(3, "zoom PANEL STEPS");
        zoom(base, panel, float(parse_number(w[2], where)));
      } else if (op == "lens") {
        need(3, "lens PANEL perspective|orthographic");
        if (w[2] != "perspective" && w[2] != "orthographic") throw Error("lens is perspective or orthographic");
        set_lens(base, panel, w[2] == "perspective" ? Lens::kPerspective : Lens::kOrthographic);
      } else if (op == "look") {
        need(3, "look PANEL +x|-x|+y|-y|+z|-z");
        const std::string& a = w[2];
        if (a.size() != 2 || (a[0] != '+' && a[0] != '-') || a[1] < 'x' || a[1] > 'z')
          throw Error("look along +x, -x, +y, -y, +z or -z");
        look_along(base, panel, a[1] - 'x', a[0] == '-');
      } else {
        need(2, "reset PANEL");
        reset_view(panel);
      }
    } else if (op == "frames") {
      need(2, "frames N");
      const double n = parse_number(w[1], where);
      if (n < 1 || n > 100000 || n != std::floor(n)) throw Error("frames takes 1 to 100000");
      action.kind = ScriptAction::kFrames;
      action.frames = int(n);
    } else if (op == "screenshot") {
      need(2, "screenshot FILE.png");
      action.kind = ScriptAction::kScreenshot;
      action.path = w[1];
    } else {
      throw Error("unknown command '" + op +
                  "' (demo, set, time, play, pause, advance, speed, key, orbit, pan, zoom, lens, look, reset, "
                  "frames, screenshot)");
    }
  } catch (const Error& e) {
    const std::string m = e.what();
    throw Error(m.rfind(where, 0) == 0 ? m : where + ": " + m);
  }
  return action;
}

namespace {

// A single-quoted word for a POSIX shell.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string camera_spec(std::size_t panel, const Camera& c) {
  std::string out = std::to_string(panel + 1) + "=";
  for (const Vec3<float>* v : {&c.eye, &c.target, &c.up})
    for (int i = 0; i < 3; ++i) out += detail::format_float((*v)[std::size_t(i)]) + ",";
  out += c.lens == Lens::kPerspective ? "perspective," : "orthographic,";
  return out + detail::format_float(c.fov_y) + "," + detail::format_float(c.half_height);
}

std::pair<std::size_t, Camera> parse_camera_spec(const std::string& text) {
  const std::string what = "--camera " + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw Error(what + ": expected PANEL=EX,EY,EZ,TX,TY,TZ,UX,UY,UZ,LENS,FOV,HALF (as 'view --print-params' writes it)");
  const double panel = parse_finite_number(std::string_view(text).substr(0, eq), "--camera (the panel)");
  if (!(panel >= 1) || panel != std::floor(panel) || panel > 64) throw Error(what + ": the panel is a number from 1");
  std::vector<std::string> fields;
  std::size_t start = eq + 1;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (fields.size() != 12) throw Error(what + ": " + std::to_string(fields.size()) + " fields after '=', 12 are needed");
  Camera c;
  float v[11];
  for (int i = 0, j = 0; i < 12; ++i) {
    if (i == 9) {
      if (fields[9] == "perspective") {
        c.lens = Lens::kPerspective;
      } else if (fields[9] == "orthographic") {
        c.lens = Lens::kOrthographic;
      } else {
        throw Error(what + ": the lens '" + fields[9] + "' is not perspective or orthographic");
      }
      continue;
    }
    v[j++] = float(parse_finite_number(fields[std::size_t(i)], "--camera"));
  }
  c.eye = {{v[0], v[1], v[2]}}, c.target = {{v[3], v[4], v[5]}}, c.up = {{v[6], v[7], v[8]}};
  c.fov_y = v[9], c.half_height = v[10];
  if (!(c.fov_y > 0 && c.fov_y < 3.1f) || !(c.half_height > 0)) throw Error(what + ": the field of view and half-height must be > 0");
  if (c.eye == c.target) throw Error(what + ": the eye is at the target, so there is no view direction");
  return {std::size_t(panel) - 1, c};
}

std::string DemoSession::params_as_flags() const {
  std::string out;
  for (const auto& s : params_.specs()) out += "--set\n" + s.name + "=" + params_.text(s.name) + "\n";
  out += "--time\n" + detail::format_number(time) + "\n";
  for (const std::string& c : camera_specs()) out += "--camera\n" + c + "\n";
  return out;
}

std::vector<std::string> DemoSession::camera_specs() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < views_.size(); ++i)
    if (views_[i].changed) out.push_back(camera_spec(i, views_[i].flat ? views_[i].plane : views_[i].orbit.to_camera()));
  return out;
}

std::string DemoSession::render_command(int width, int height, const std::string& out) const {
  std::string line = "quatviz render " + demo_->name;
  std::string flags = params_as_flags();
  std::size_t start = 0;
  while (start < flags.size()) {
    const std::size_t nl = flags.find('\n', start);
    const std::string word = flags.substr(start, nl - start);
    line += " " + (word.rfind("--", 0) == 0 ? word : shell_quoted(word));
    start = nl + 1;
  }
  return line + " --size " + std::to_string(width) + "x" + std::to_string(height) + " --out " + shell_quoted(out);
}

}  // namespace qv::demos
