#pragma once
/// @file
/// A demo's interactive state apart from any window or widget: the demo and its parameters, the
/// timeline, per-panel camera changes (orbit, pan, zoom, lens, looking along an axis), the
/// keyframe editor, and the script commands that drive all of these for tests. The native
/// viewer (`quatviz view`) and the web page (web/) read the mouse and their widgets into calls
/// here; tests call them directly. Scenes only: no GL, no GUI.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv::demos {

/// A panel's camera as the user has changed it.
struct PanelView {
  bool changed = false;
  bool flat = false;  // a plane figure: pan and zoom only
  OrbitCamera orbit;  // 3D panels
  Camera plane;       // flat panels
};

/// A panel's camera as text, what `render --camera` reads and `view --print-params` writes:
/// "PANEL=EX,EY,EZ,TX,TY,TZ,UX,UY,UZ,LENS,FOV,HALF" (PANEL from 1; eye, target, up; LENS
/// perspective or orthographic; the field of view in radians and the orthographic half-height),
/// the floats in the digits that read back exactly.
std::string camera_spec(std::size_t panel, const Camera& camera);
/// Parses a camera_spec; errors (qv::Error) name the text and what is wrong. Returns the panel
/// index from 0.
std::pair<std::size_t, Camera> parse_camera_spec(const std::string& text);

/// What a script line asks the window loop to do.
struct ScriptAction {
  enum Kind { kNone, kFrames, kScreenshot } kind = kNone;
  int frames = 0;
  std::string path;
};

class DemoSession {
 public:
  explicit DemoSession(const demos::Demo& demo);

  const demos::Demo& demo() const noexcept { return *demo_; }
  demos::Params& params() noexcept { return params_; }
  const demos::Params& params() const noexcept { return params_; }
  /// Switches demo: its default parameters, the timeline at its gallery time, cameras reset.
  void select_demo(const demos::Demo& demo);

  /// The timeline.
  double time = 0;
  double speed = 1;
  bool playing = false;
  bool loop = true;
  /// Moves the timeline by `seconds` of wall time (times speed) when playing: wraps when looping,
  /// else stops at the end.
  void advance(double seconds);
  /// Sets the time, clamped to the demo's loop.
  void set_time(double t);

  /// The demo's figure now, as the demo builds it: built again only when the demo, its
  /// parameters or the time change.
  /// If the demo refuses the parameters (qv::Error), the last good scene stays and the reason is
  /// in scene_error() until a build succeeds.
  const Figure& scene();
  const std::string& scene_error() const noexcept { return scene_error_; }
  /// The figure to draw: the scene with the user's camera changes applied and its panels placed
  /// in `area` (fractions of the window). Kept and updated in place, so a frame copies nothing.
  const Figure& shown(Rect area = {});
  /// A fresh build with the camera changes applied (tests).
  Figure figure() const;

  /// Camera changes to panel `panel` of `base` (the figure as the demo builds it), in pixels of
  /// a panel of width × height: orbit by a drag, pan by a drag, zoom by wheel steps.
  void orbit(const Figure& base, std::size_t panel, float dx, float dy, float height);
  void pan(const Figure& base, std::size_t panel, float dx, float dy, float width, float height);
  void zoom(const Figure& base, std::size_t panel, float steps);
  void set_lens(const Figure& base, std::size_t panel, Lens lens);
  /// Looks at the panel's target along −axis (axis 0, 1, 2; negative: from the other side).
  void look_along(const Figure& base, std::size_t panel, int axis, bool negative);
  /// Sets panel `panel`'s camera to `camera` (what parse_camera_spec reads back from
  /// params_as_flags): a plane figure's as it is, a 3D panel's as the orbit about its target
  /// that gives it (up is +z, as orbiting keeps it).
  void set_camera(const Figure& base, std::size_t panel, const Camera& camera);
  /// Undoes the changes to one panel, or to all.
  void reset_view(std::optional<std::size_t> panel = std::nullopt);
  const std::vector<PanelView>& views() const noexcept { return views_; }

  /// The keyframe editor, for demos with a keys parameter.
  bool has_keys() const { return !keys_name_.empty(); }
  const demos::KeyList& keys() const;
  std::size_t selected_key = 0;
  /// Adds a key after the selected one (half-way in time and orientation to the next, or a
  /// second past the last), and selects it.
  void add_key();
  void delete_key(std::size_t index);
  /// Moves a key's orientation to another place in the list (times stay where they are).
  void move_key(std::size_t from, std::size_t to);
  void set_key(std::size_t index, const Quat<double>& q);
  void set_key_time(std::size_t index, double time);
  /// Turns a key by a virtual-trackball drag in a panel (pixels; the panel's camera gives the
  /// axes): dragging right turns it about the view's up direction, dragging down about its right.
  void drag_key(const Figure& base, std::size_t panel, std::size_t index, float dx, float dy, float height);

  /// Runs one script line (see docs/viewer.md); errors name `where` (file:line).
  ScriptAction run_script_line(std::string_view line, const std::string& where);

  /// The changed panels' cameras as `render --camera` texts (camera_spec), in panel order.
  std::vector<std::string> camera_specs() const;
  /// The session as `render` arguments, one per line: --set NAME=VALUE for every parameter, --time
  /// T, and --camera SPEC for each panel whose camera was changed (render draws the same picture).
  std::string params_as_flags() const;
  /// The same as one shell command line, `quatviz render DEMO ... --size WxH --out PATH`.
  std::string render_command(int width, int height, const std::string& out) const;

 private:
  PanelView& view_for(const Figure& base, std::size_t panel);
  void set_keys(demos::KeyList keys);

  const demos::Demo* demo_;
  demos::Params params_;
  /// The scene cache and what it was built from; the shown copy and the area it was placed in.
  std::optional<Figure> scene_, shown_;
  std::optional<demos::Params> scene_params_;
  const demos::Demo* scene_demo_ = nullptr;
  double scene_time_ = 0;
  bool shown_stale_ = true;
  std::string scene_error_;
  std::vector<PanelView> views_;
  std::string keys_name_;
};

}  // namespace qv::demos
