// quatviz render, gallery and demos: the notes' demos as pictures and animations, rendered
// headless (EGL; llvmpipe when there is no GPU), and the list of demos and their parameters.

#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "demo_args.hpp"
#include "quatviz/demos/session.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/scene/output_file.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/platform/headless_context.hpp"

namespace qv::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kRenderHelp =
    R"(Renders one demo of the notes headless (no display needed; Mesa's llvmpipe when there is no GPU),
a still to FILE.png, or with --frames an animation to FILE.mp4 (through ffmpeg when it is
installed, Debian: ffmpeg; else a numbered PNG sequence FILE-0001.png ...). Parameter values may
be written as pi, pi/2, -3pi/4; toggles as on/off. Files appear whole or not at all (written as
FILE.partial, then renamed).)";
constexpr const char* kRenderExamples = R"(examples:
  quatviz render growing-quaternion --set theta=pi/2 --out growing.png
  quatviz render keyframe-animation --set scheme=squad --set space=expmap --frames 120 --out flight.mp4)";

struct RenderOptions {
  std::string demo, out, keys, size = "1280x960";
  std::vector<std::string> sets, cameras;
  std::optional<double> time;
  double fps = 30;
  long samples = 4;
  std::optional<long> frames;
};

struct GalleryOptions {
  std::string out, size = "1280x960", only;
  long samples = 4;
};

constexpr const char* kGalleryHelp =
    R"(Renders every demo of the notes at its defaults (the notes' multi-panel figures as panels) into
DIR/NAME.png, and writes DIR/index.html with each image, its caption, the section of the notes
it comes from, and its parameters. Headless: no display needed.)";
constexpr const char* kGalleryExample = "example: quatviz gallery --out gallery && xdg-open gallery/index.html";

constexpr const char* kDemosHelp = R"(Lists the demos of the notes, or one demo's parameters: name, kind, range or choices, default,
and what it does. The same parameters are render's --set flags and the viewer's widgets.
)";

bool has_program(const char* name) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string_view rest = path;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const fs::path candidate = fs::path(std::string(rest.substr(0, colon))) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return false;
}

// A progress bar on the terminal (stderr), or nothing when stderr is not one.
class Progress {
 public:
  Progress(int total, std::string what) : total_(total), what_(std::move(what)), tty_(::isatty(2) != 0) {}
  void update(int done) {
    if (!tty_) return;
    const int width = 40, filled = total_ > 0 ? done * width / total_ : width;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d", what_.c_str(), std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), '.').c_str(), done, total_);
    if (done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  int total_;
  std::string what_;
  bool tty_;
};

fs::path numbered(const fs::path& out, int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "-%04d.png", index);
  return out.parent_path() / (out.stem().string() + buf);
}

void check_output_folder(const fs::path& out) {
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(dir)) throw Error(out.string() + ": the folder " + dir.string() + " does not exist");
}

void write_animation_mp4(const demos::Demo& demo, const std::function<Figure(double)>& scene_at, gl::Renderer& renderer,
                         Size size, int samples, int frames, double fps, double span, const fs::path& out) {
  // ffmpeg writes a temporary of ours (O_EXCL, removed on failure or a signal), renamed on success.
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const TemporaryFile temporary(folder, out.filename().string());
  const fs::path& partial = temporary.path();
  // ffmpeg reads raw RGBA frames on its standard input; run without a shell, so no file name
  // can be taken for shell syntax.
  const std::string video_size = std::to_string(size.width) + "x" + std::to_string(size.height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> words{"ffmpeg",      "-loglevel", "error",         "-y",
                                 "-f",          "rawvideo",  "-pixel_format", "rgba",
                                 "-video_size", video_size,  "-framerate",    rate,
                                 "-i",          "-",         "-c:v",          "libx264",
                                 "-pix_fmt",    "yuv420p",   "-vf",           "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                 "-f",          "mp4",       partial.string()};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) throw Error(out.string() + ": cannot start ffmpeg (no pipe)");
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(fds[0], 0);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execvp("ffmpeg", argv.data());
    std::_Exit(127);
  }
  ::close(fds[0]);
  if (child < 0) {
    ::close(fds[1]);
    throw Error(out.string() + ": cannot start ffmpeg");
  }
  // A failing ffmpeg closes the pipe: report it as an error, not die of SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::FILE* pipe = ::fdopen(fds[1], "wb");
  auto finish = [&] {
    std::fclose(pipe);
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  Progress progress(frames, "render " + demo.name);
  bool ok = true;
  try {
    for (int i = 0; i < frames && ok; ++i) {
      const double t = frames > 1 ? span * i / frames : demo.gallery_time;
      const gl::Image image = renderer.render(scene_at(t), size.width, size.height, samples);
      ok = std::fwrite(image.rgba.data(), 1, image.rgba.size(), pipe) == image.rgba.size();
      progress.update(i + 1);
    }
  } catch (...) {
    finish();
    throw;
  }
  const int status = finish();
  if (!ok || status != 0) throw Error(out.string() + ": ffmpeg failed (status " + std::to_string(status) + ")");
  std::error_code ec;
  fs::rename(partial, out, ec);
  if (ec) throw Error("cannot write " + out.string() + ": " + ec.message());
}

int render_command(const RenderOptions& o, bool parse_only) {
  const demos::Demo& demo = demos::find_demo(o.demo);
  const demos::Params params = demo_params(demo, o.sets, o.keys);
  std::vector<std::pair<std::size_t, Camera>> cameras;
  for (const std::string& c : o.cameras) cameras.push_back(demos::parse_camera_spec(c));
  // The demo's figure at time t with the cameras given in place of its own.
  const auto scene_at = [&](double t) {
    Figure f = demos::build_scene(demo, params, t);
    for (const auto& [panel, camera] : cameras) {
      if (panel >= f.panels.size())
        throw Error("--camera: panel " + std::to_string(panel + 1) + " does not exist (" + demo.name + " has " +
                    std::to_string(f.panels.size()) + ")");
      f.panels[panel].camera = camera;
    }
    return f;
  };
  const double time = o.time.value_or(demo.gallery_time);
  const Size size = parse_size(o.size, 16);
  const int samples = int(o.samples);
  const int frames = int(o.frames.value_or(1));
  const double fps = o.fps;
  if (!(fps > 0 && fps <= 240)) throw Error("--fps: " + detail::format_number(fps) + " is outside (0, 240]");
  const fs::path out(o.out);
  check_output_folder(out);
  if (!o.frames && out.extension() != ".png")
    throw Error("--out " + out.string() + ": a still is written as .png (use --frames N for an animation)");
  // Build once before making a context, so a bad parameter is reported without touching GL.
  (void)scene_at(std::min(time, demo.duration));
  if (parse_only) return 0;

  platform::HeadlessContext context;
  gl::Renderer renderer;
  if (!o.frames) {
    gl::write_png(out, renderer.render(scene_at(time), size.width, size.height, samples));
    std::printf("%s\n", out.c_str());
    return 0;
  }
  const double span = demo.duration > 0 ? demo.duration : frames / fps;
  if (demo.duration <= 0 && frames > 1)
    std::fprintf(stderr,
                 "quatviz render: %s does not move with time (nothing in it is animated): the %d frames are the same "
                 "picture; vary a parameter with --set instead\n",
                 demo.name.c_str(), frames);
  if (out.extension() == ".mp4" && has_program("ffmpeg")) {
    write_animation_mp4(demo, scene_at, renderer, size, samples, frames, fps, span, out);
    std::printf("%s (%d frames at %g fps)\n", out.c_str(), frames, fps);
    return 0;
  }
  if (out.extension() == ".mp4")
    std::fprintf(stderr, "quatviz render: ffmpeg is not installed (Debian: ffmpeg); writing a numbered PNG sequence\n");
  Progress progress(frames, "render " + demo.name);
  for (int i = 0; i < frames; ++i) {
    const double t = span * i / frames;
    gl::write_png(numbered(out, i + 1), renderer.render(scene_at(t), size.width, size.height, samples));
    progress.update(i + 1);
  }
  std::printf("%s .. %s (%d frames at %g fps)\n", numbered(out, 1).c_str(), numbered(out, frames).c_str(), frames, fps);
  return 0;
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string param_range(const demos::ParamSpec& s) {
  char buf[96];
  switch (s.kind) {
    case demos::ParamKind::kNumber:
      std::snprintf(buf, sizeof buf, "%g .. %g", s.min, s.max);
      return buf;
    case demos::ParamKind::kInteger:
      std::snprintf(buf, sizeof buf, "%ld .. %ld", long(s.min), long(s.max));
      return buf;
    case demos::ParamKind::kToggle:
      return "on | off";
    case demos::ParamKind::kChoice: {
      std::string t;
      for (const auto& c : s.choices) t += (t.empty() ? "" : " | ") + c;
      return t;
    }
    case demos::ParamKind::kColor:
      return "#rrggbb";
    case demos::ParamKind::kKeys:
      std::snprintf(buf, sizeof buf, "%ld .. %ld keys", long(s.min), long(s.max));
      return buf;
  }
  return {};
}

// A parameter's value as a person reads it (params.text round-trips, with 17 digits).
std::string display_value(const demos::Params& params, const demos::ParamSpec& s) {
  char buf[64];
  switch (s.kind) {
    case demos::ParamKind::kNumber:
      std::snprintf(buf, sizeof buf, "%g", params.number(s.name));
      return buf;
    case demos::ParamKind::kKeys:
      return std::to_string(params.keys(s.name).size()) + " keys";
    default:
      return params.text(s.name);
  }
}

int gallery_command(const GalleryOptions& o, bool parse_only) {
  const fs::path dir(o.out);
  const Size size = parse_size(o.size, 16);
  const int samples = int(o.samples);
  std::vector<const demos::Demo*> chosen;
  if (!o.only.empty()) {
    std::string_view only = o.only;
    while (!only.empty()) {
      const std::size_t comma = only.find(',');
      chosen.push_back(&demos::find_demo(only.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      only.remove_prefix(comma + 1);
    }
  } else {
    for (const demos::Demo& d : demos::all_demos()) chosen.push_back(&d);
  }
  if (parse_only) return 0;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error(dir.string() + ": cannot make the folder (" + ec.message() + ")");

  const auto start = Clock::now();
  platform::HeadlessContext context;
  gl::Renderer renderer;
  std::printf("gallery: %zu demos at %dx%d on %s\n", chosen.size(), size.width, size.height,
              renderer.context_description().c_str());
  std::string cards;
  for (const demos::Demo* demo : chosen) {
    const auto t0 = Clock::now();
    const demos::Params params = demo->default_params();
    const Figure figure = demos::build_scene(*demo, params, demo->gallery_time);
    gl::write_png(dir / (demo->name + ".png"), renderer.render(figure, size.width, size.height, samples));
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("  %-20s %6.2f s\n", demo->name.c_str(), seconds);
    std::fflush(stdout);
    std::string table;
    for (const auto& s : demo->params)
      table += "<tr><td><code>" + html_escape(s.name) + "</code></td><td>" + html_escape(display_value(params, s)) +
               "</td><td>" + html_escape(param_range(s)) + "</td><td>" + html_escape(s.help) + "</td></tr>\n";
    cards += "<section id=\"" + demo->name + "\">\n<h2>" + html_escape(demo->title) + "</h2>\n<p class=\"section\">" +
             html_escape(demo->section) + "</p>\n<a href=\"" + demo->name + ".png\"><img src=\"" + demo->name +
             ".png\" alt=\"" + html_escape(demo->title) + "\" width=\"" + std::to_string(size.width / 2) +
             "\"></a>\n<p>" + html_escape(demo->caption) + "</p>\n<p><code>quatviz render " + demo->name + " --out " +
             demo->name +
             ".png</code></p>\n<details><summary>parameters</summary><table>\n<tr><th>name</th><th>default</th>"
             "<th>range</th><th>what it does</th></tr>\n" +
             table + "</table></details>\n</section>\n";
  }
  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>QuatViz gallery: Visualizing "
      "Quaternions, Part II</title>\n<style>body{font-family:sans-serif;max-width:" +
      std::to_string(size.width / 2 + 80) +
      "px;margin:2em auto;color:#222}section{margin-bottom:3em}img{border:1px solid #ccc;max-width:100%}"
      ".section{color:#666;font-style:italic}table{border-collapse:collapse}td,th{border:1px solid #ddd;"
      "padding:2px 6px;text-align:left}</style>\n</head>\n<body>\n<h1>QuatViz gallery</h1>\n<p>Every figure and demo "
      "of Andrew J. Hanson's <em>Visualizing Quaternions, Part II: Visualizing Quaternion Geometry</em>, rendered by "
      "QuatViz (" +
      html_escape(renderer.context_description()) +
      "). <code>quatviz view DEMO</code> drives them "
      "live; <code>quatviz render DEMO --set NAME=VALUE</code> renders one with other parameters.</p>\n" +
      cards + "</body>\n</html>\n";
  const fs::path index = dir / "index.html";
  OutputFile page(index.string());
  std::fwrite(html.data(), 1, html.size(), page.get());
  page.commit();
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("gallery: %zu images in %.1f s; open %s\n", chosen.size(), total, fs::absolute(index).c_str());
  return 0;
}

int demos_command(const std::string& name) {
  if (name.empty()) {
    for (const demos::Demo& d : demos::all_demos())
      std::printf("%-20s %s%s\n", d.name.c_str(), d.title.c_str(), d.duration > 0 ? "  (animated)" : "");
    std::printf("\n'quatviz demos DEMO' lists a demo's parameters; 'quatviz render DEMO --out FILE.png' renders it.\n");
    return 0;
  }
  const demos::Demo& d = demos::find_demo(name);
  const demos::Params params = d.default_params();
  std::printf("%s: %s\n%s\nsection: %s\n", d.name.c_str(), d.title.c_str(), d.caption.c_str(), d.section.c_str());
  if (d.duration > 0) std::printf("animated: loops every %g s (--time 0 .. %g)\n", d.duration, d.duration);
  std::printf("\nparameters (--set NAME=VALUE):\n");
  for (const auto& s : d.params)
    std::printf("  %-18s %-8s default %-10s %-28s %s\n", s.name.c_str(), std::string(demos::to_string(s.kind)).c_str(),
                display_value(params, s).c_str(), param_range(s).c_str(), s.help.c_str());
  return 0;
}

}  // namespace

Runner declare_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  describe(app, std::string(kRenderHelp) + "\n\n" + kRenderExamples);
  positional_option(app, "demo", o->demo, "the demo ('quatviz demos' lists them)", true);
  repeated_option(app, "--set", o->sets, "NAME=VALUE: a parameter of the demo (repeatable; 'quatviz demos DEMO' lists them)");
  repeated_option(app, "--camera", o->cameras,
                  "PANEL=EX,EY,EZ,TX,TY,TZ,UX,UY,UZ,LENS,FOV,HALF: a panel's camera in place of the demo's (repeatable; "
                  "'quatviz view --print-params' and the viewer's screenshots write them)");
  text_option(app, "--keys", o->keys,
              "keyframes for a demo that takes them: a CSV of t,w,x,y,z, as 'quatviz interp' reads and the viewer saves");
  number_option(app, "--time", o->time, "seconds into the demo's animation (default: the gallery's time)", 0);
  text_option(app, "--size", o->size, "the image's size in pixels, WxH");
  integer_option(app, "--samples", o->samples, "MSAA samples", 1, 16);
  integer_option(app, "--frames", o->frames,
                 "an animation of N frames over the demo's loop (or N/fps seconds if it does not loop)", 1, 100000);
  number_option(app, "--fps", o->fps, "the animation's frames a second (0, 240]");
  require(text_option(app, "--out", o->out, "FILE.png, or FILE.mp4 (FILE.png: a numbered sequence) with --frames"));
  return [o](bool parse_only) { return render_command(*o, parse_only); };
}

Runner declare_gallery(CLI::App& app) {
  auto o = std::make_shared<GalleryOptions>();
  describe(app, std::string(kGalleryHelp) + "\n\n" + kGalleryExample);
  require(text_option(app, "--out", o->out, "the folder to write (made if missing)"));
  text_option(app, "--size", o->size, "the images' size in pixels, WxH");
  integer_option(app, "--samples", o->samples, "MSAA samples", 1, 16);
  text_option(app, "--only", o->only, "NAME,NAME...: just these demos");
  return [o](bool parse_only) { return gallery_command(*o, parse_only); };
}

Runner declare_demos(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  describe(app, kDemosHelp);
  positional_option(app, "demo", *name, "one demo whose parameters to list", false);
  return [name](bool parse_only) { return parse_only ? 0 : demos_command(*name); };
}

}  // namespace qv::app
