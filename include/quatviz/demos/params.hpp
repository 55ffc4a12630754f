#pragma once
/// @file
/// Typed demo parameters. A demo declares its parameters once (name, kind, range, default,
/// one-line help); the viewer makes widgets from the declarations, the command line reads
/// `--set NAME=VALUE` against them, and build_scene reads the values by name and type.

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/scene/mesh.hpp"

namespace qv::demos {

/// What kind of value a parameter holds (and so which widget shows it).
enum class ParamKind { kNumber, kInteger, kToggle, kChoice, kColor, kKeys };

/// One key of an orientation track: a time and a unit quaternion.
struct TimedKey {
  double time = 0;
  Quat<double> q{};
  friend bool operator==(const TimedKey&, const TimedKey&) = default;
};
/// A keyframe list, times strictly increasing.
using KeyList = std::vector<TimedKey>;

/// A parameter's value; the alternative's index is its ParamKind.
using ParamValue = std::variant<double, long, bool, std::string, Rgba, KeyList>;

/// One parameter's declaration.
struct ParamSpec {
  std::string name;  ///< lower-case words joined by '-', e.g. "axis-tilt"
  ParamKind kind = ParamKind::kNumber;
  std::string help;                  ///< one line
  double min = 0, max = 1;           ///< numbers and integers, inclusive
  std::vector<std::string> choices;  ///< choices
  ParamValue fallback;               ///< the default

  /// A real number in [min, max].
  static ParamSpec number(std::string name, double min, double max, double fallback, std::string help);
  /// An integer in [min, max].
  static ParamSpec integer(std::string name, long min, long max, long fallback, std::string help);
  /// On or off.
  static ParamSpec toggle(std::string name, bool fallback, std::string help);
  /// One of `choices` (fallback must be one of them).
  static ParamSpec choice(std::string name, std::vector<std::string> choices, std::string fallback, std::string help);
  /// A colour.
  static ParamSpec color(std::string name, Rgba fallback, std::string help);
  /// A keyframe list of min_count to max_count keys.
  static ParamSpec keys(std::string name, long min_count, long max_count, KeyList fallback, std::string help);
};

/// A demo's parameter values, each checked against its declaration.
class Params {
 public:
  /// Every parameter at its default. Errors: two declarations of one name, or a default of the
  /// wrong kind or out of its range (a bug in the demo; the message names it).
  explicit Params(std::span<const ParamSpec> specs);

  const std::vector<ParamSpec>& specs() const noexcept { return specs_; }
  const ParamSpec& spec(std::string_view name) const;
  const ParamValue& value(std::string_view name) const;

  /// Typed reads; errors name the parameter and its actual kind.
  double number(std::string_view name) const;
  long integer(std::string_view name) const;
  bool toggle(std::string_view name) const;
  const std::string& choice(std::string_view name) const;
  Rgba color(std::string_view name) const;
  const KeyList& keys(std::string_view name) const;

  /// Sets a value (of the declared kind; an integer may be given as a whole double; keys are
  /// normalized). Errors (qv::Error): an unknown name (listing the names), a wrong kind, a value
  /// out of range or not among the choices, a NaN; keys: a count outside the range, times that
  /// do not increase strictly, a quaternion that is zero or not finite (naming the key).
  void set(std::string_view name, const ParamValue& value);
  /// Parses text for the parameter: numbers as C reads them ("0.5", "-1e-3"; also "pi", "pi/2",
  /// "2pi" and "-pi/4"), integers, toggles as on/off/true/false/1/0/yes/no, choices by name,
  /// colours as #rrggbb, #rrggbbaa or r,g,b[,a] in [0, 1], keys as "t:w,x,y,z;t:w,x,y,z;...".
  void set_text(std::string_view name, std::string_view text);
  /// "NAME=VALUE", as `--set` gives it.
  void assign(std::string_view assignment);

  /// The value as text that set_text reads back to the same value.
  std::string text(std::string_view name) const;

  /// The same parameters with the same values.
  friend bool operator==(const Params& a, const Params& b) noexcept {
    if (a.values_ != b.values_ || a.specs_.size() != b.specs_.size()) return false;
    for (std::size_t i = 0; i < a.specs_.size(); ++i)
      if (a.specs_[i].name != b.specs_[i].name) return false;
    return true;
  }

 private:
  std::size_t index(std::string_view name) const;
  std::vector<ParamSpec> specs_;
  std::vector<ParamValue> values_;
};

/// "number", "integer", "toggle", "choice", "colour", "keys".
std::string_view to_string(ParamKind kind) noexcept;

/// The name of the parameters' keyframe list (the first of kind kKeys); empty if there is none.
std::string keyframe_param(const Params& params);

}  // namespace qv::demos
