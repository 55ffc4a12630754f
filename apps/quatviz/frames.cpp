// quatviz frames: the frame family of a curve (analytic, or a polyline from CSV) as a CSV of
// points and sign-continuous unit quaternions.

#include <algorithm>
#include <cstdio>
#include <limits>
#include <deque>
#include <optional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "curve_args.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv::app {

namespace {

constexpr const char* kDescription = R"(Writes the frames of a curve as i,px,py,pz,w,x,y,z: the point, then the frame as a unit
quaternion whose rotation matrix has the columns (T, N, B) for frenet and (T, U, V) for parallel
and rmf, sign-continuous along the curve. Curves: circle, helix, torus-knot, trefoil, inflection
(N samples), or --in FILE with columns x,y,z (a polyline, its other columns ignored; it is closed
when its last point repeats its first; --samples is then not used). --close spreads a closed curve's holonomy so its
transported frame closes. The last line on standard error says whether the quaternion curve
closes, ends at -q0 (it closes twice around), or is open. '-' reads standard input or writes
standard output.)";
constexpr const char* kExample = "example: quatviz frames --curve trefoil --frame frenet --samples 400 --out trefoil.csv";

struct FramesOptions {
  std::string curve, in, frame, out;
  long precision = 17;
  std::optional<long> samples;
  CurveArgs shape;
  bool close = false;
  TableOptions table;
};

// A bounding box, for the scale-free curvature threshold.
struct Box {
  Vec3<double> lo{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
  Vec3<double> hi{{-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()}};
  void add(const Vec3<double>& p) {
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  // The extent in halves, so that a box spanning ±max stays finite.
  double diagonal() const { return 2 * stable_norm(hi * 0.5 - lo * 0.5); }
};

// A polyline read from CSV in passes, holding a few points at a time: the first pass counts the
// points, measures the box, keeps the first and last three, checks that no two consecutive points
// are equal (naming their lines) and sees whether the last repeats the first (a closed curve).
class PolylineFile {
 public:
  PolylineFile(const std::string& path, const std::string& name, const TableOptions& table)
      : path_(path), name_(name), table_(table) {
    std::optional<CsvReader> reader;
    open(reader);
    CsvReader& in = *reader;
    double v[3];
    Vec3<double> previous{};
    std::size_t previous_line = 0;
    while (in.next(std::span<double>(v, 3))) {
      const Vec3<double> p{{v[0], v[1], v[2]}};
      if (n_ > 0 && p == previous)
        throw Error(in.path() + ":" + std::to_string(in.line()) + ": the point repeats the one on line " +
                    std::to_string(previous_line) + ", so there is no tangent between them");
      if (head_.size() < 3) head_.push_back(p);
      tail_.push_back(p);
      if (tail_.size() > 4) tail_.erase(tail_.begin());
      if (n_ == 0) first_ = p;
      box_.add(p);
      previous = p;
      previous_line = in.line();
      ++n_;
    }
    closed_ = n_ > 3 && previous == first_;
    if (closed_) {
      --n_;
      tail_.pop_back();
    } else if (tail_.size() > 3) {
      tail_.erase(tail_.begin());
    }
    const std::size_t need = closed_ ? 3 : 2;
    if (n_ < need) throw Error(in.path() + ": a polyline needs at least " + std::to_string(need) + " points, got " + std::to_string(n_));
    size_ = box_.diagonal();
  }

  std::size_t count() const noexcept { return n_; }
  bool closed() const noexcept { return closed_; }

  CurvePoint<double> sample(std::size_t i) {
    const auto si = std::ptrdiff_t(i), n = std::ptrdiff_t(n_);
    auto vertex = [&](std::ptrdiff_t k) {
      const bool has_prev = closed_ || k > 0, has_next = closed_ || k + 1 < n;
      const Vec3<double> prev = has_prev ? point(k - 1) : Vec3<double>{}, cur = point(k), next = has_next ? point(k + 1) : Vec3<double>{};
      return polyline_point(has_prev ? &prev : nullptr, cur, has_next ? &next : nullptr);
    };
    CurvePoint<double> p = vertex(si);
    if (!closed_ && n >= 3 && (si == 0 || si == n - 1)) inherit_end(p, vertex(si == 0 ? 1 : n - 2));
    apply_curvature_threshold(p, size_, kDefaultCurvatureThreshold<double>);
    return p;
  }

 private:
  void open(std::optional<CsvReader>& reader) const {
    reader.emplace(path_, name_, table_);
    const std::string_view cols[] = {"x", "y", "z"};
    reader->select(cols, {}, OtherColumns::kIgnore);
  }

  // Point k (wrapping on closed curves), from the kept ends or a window read forward.
  Vec3<double> point(std::ptrdiff_t k) {
    const auto n = std::ptrdiff_t(n_);
    k = ((k % n) + n) % n;
    if (k < std::ptrdiff_t(head_.size())) return head_[std::size_t(k)];
    if (k >= n - std::ptrdiff_t(tail_.size())) return tail_[std::size_t(k - (n - std::ptrdiff_t(tail_.size())))];
    if (!reader_ || k < window_first_) {  // a new pass: read from the start again
      open(reader_);
      window_.clear();
      window_first_ = 0;
      read_ = 0;
    }
    double v[3];
    while (std::ptrdiff_t(read_) <= k) {
      if (!reader_->next(std::span<double>(v, 3))) throw Error(name_ + ": the input changed between two passes");
      window_.push_back(Vec3<double>{{v[0], v[1], v[2]}});
      ++read_;
      if (window_.size() > 8) {
        window_.pop_front();
        ++window_first_;
      }
    }
    return window_[std::size_t(k - window_first_)];
  }

  std::string path_, name_;
  TableOptions table_;
  std::size_t n_ = 0;
  bool closed_ = false;
  Vec3<double> first_{};
  std::vector<Vec3<double>> head_, tail_;
  Box box_;
  double size_ = 0;
  std::optional<CsvReader> reader_;
  std::deque<Vec3<double>> window_;
  std::ptrdiff_t window_first_ = 0;
  std::size_t read_ = 0;
};

int frames(const FramesOptions& o, bool parse_only) {
  if (o.curve.empty() == o.in.empty()) throw Error("give one of --curve NAME or --in FILE");
  const FrameKind kind = parse_frame_kind(o.frame);
  const int precision = int(o.precision);
  std::unique_ptr<AnalyticCurve<double>> curve;
  std::size_t count = 0;
  if (!o.curve.empty()) {
    if (!o.samples) throw Error("--samples is required with --curve");
    curve = make_curve_from(o.curve, o.shape);
    count = std::size_t(*o.samples);
  }
  if (parse_only) return 0;  // the arguments are valid; no file is touched
  FrameOptions<double> options;
  options.close = o.close;
  const std::vector<std::string> header{"i", "px", "py", "pz", "w", "x", "y", "z"};
  CsvWriter out(o.out, header, precision);
  const auto emit = [&out](std::size_t i, const FrameSample<double>& f) {
    const double row[] = {double(i), f.position[0], f.position[1], f.position[2], f.q.w, f.q.x, f.q.y, f.q.z};
    out.row(row);
  };
  FrameSource<double> source;
  std::optional<InputSpool> spool;  // a polyline is read in passes: standard input is spooled
  std::optional<PolylineFile> file;
  if (curve) {
    // Samples are computed as they are asked for; a first sweep finds the curve's size.
    const bool closed = curve->closed();
    if (count < (closed ? 3u : 2u)) throw Error(curve->name() + ": needs at least " + std::to_string(closed ? 3 : 2) + " samples");
    const double a = curve->begin(), b = curve->end();
    const std::size_t steps = closed ? count : count - 1;
    auto s_at = [=](std::size_t i) { return i + 1 == count && !closed ? b : a + (b - a) * double(i) / double(steps); };
    Box box;
    for (std::size_t i = 0; i < count; ++i) box.add(curve->jet(s_at(i)).position);
    const double size = box.diagonal();
    source.count = count;
    source.closed = closed;
    source.at = [&, s_at, size](std::size_t i) {
      CurvePoint<double> p = analytic_point(*curve, s_at(i));
      apply_curvature_threshold(p, size, kDefaultCurvatureThreshold<double>);
      return p;
    };
  } else {
    spool.emplace(o.in);
    file.emplace(spool->path(), spool->name(), o.table);
    source.count = file->count();
    source.closed = file->closed();
    source.at = [&file](std::size_t i) { return file->sample(i); };
  }
  const FrameSummary<double> family = stream_frames<double>(source, kind, options, emit);
  out.finish();
  const bool closed_curve = source.closed;
  if (kind == FrameKind::kFrenet && family.undefined_count)
    std::fprintf(stderr, "quatviz: the Frenet frame is undefined (zero curvature) at %zu of %zu samples\n",
                 family.undefined_count, source.count);
  if (closed_curve && kind != FrameKind::kFrenet)
    std::fprintf(stderr, "quatviz: holonomy %.17g rad%s\n", family.holonomy, family.holonomy_corrected ? ", spread to close" : "");
  std::fprintf(stderr, "quaternion curve %s\n",
               family.closure == QuaternionClosure::kCloses           ? "closes"
               : family.closure == QuaternionClosure::kEndsAtAntipode ? "ends at -q0"
                                                                      : "is open");
  return 0;
}

}  // namespace

Runner declare_frames(CLI::App& app) {
  auto o = std::make_shared<FramesOptions>();
  describe(app, std::string(kDescription) + "\n\n" + kExample);
  text_option(app, "--curve", o->curve, "an analytic curve: circle, helix, torus-knot, trefoil, inflection");
  text_option(app, "--in", o->in, "or a polyline: a CSV of x,y,z ('-': standard input)");
  declare_curve_args(app, o->shape);
  require(text_option(app, "--frame", o->frame, "frenet, parallel or rmf"));
  integer_option(app, "--samples", o->samples, "samples along an analytic curve", 2, 1000000000);
  require(text_option(app, "--out", o->out, "the frames' CSV ('-': standard output)"));
  flag_option(app, "--close", o->close, "spread a closed curve's holonomy so its transported frame closes");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "x,y,z");
  return [o](bool parse_only) { return frames(*o, parse_only); };
}

}  // namespace qv::app
