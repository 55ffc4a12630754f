#include "quatviz/demos/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "quatviz/core/error.hpp"

namespace qv::demos {

namespace {

constexpr std::string_view kKindNames[] = {"number", "integer", "toggle", "choice", "colour", "keys"};

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return std::string(s);
}

// A finite number as qv::parse_number reads it (NaN and infinities are no parameter's value).
bool parse_double(std::string_view s, double& out) { return qv::parse_number(s, out) == NumberText::kFinite; }

// A number, or a multiple or fraction of pi: "pi", "-pi/2", "2pi", "0.5pi", "3*pi/4".
bool parse_number(std::string_view s, double& out) {
  if (parse_double(s, out)) return true;
  const std::size_t at = s.find("pi");
  if (at == std::string_view::npos) return false;
  std::string_view head = s.substr(0, at), tail = s.substr(at + 2);
  double factor = 1;
  if (!head.empty() && head.back() == '*') head.remove_suffix(1);
  if (head == "-")
    factor = -1;
  else if (!head.empty() && head != "+" && !parse_double(head, factor))
    return false;
  double divisor = 1;
  if (!tail.empty()) {
    if (tail.front() != '/' || !parse_double(tail.substr(1), divisor) || divisor == 0) return false;
  }
  out = factor * std::numbers::pi / divisor;
  return true;
}

std::string format(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string range_text(const ParamSpec& s) {
  if (s.kind == ParamKind::kInteger)
    return "[" + std::to_string(long(s.min)) + ", " + std::to_string(long(s.max)) + "]";
  return "[" + format(s.min) + ", " + format(s.max) + "]";
}

std::string choices_text(const ParamSpec& s) {
  std::string t;
  for (const auto& c : s.choices) t += (t.empty() ? "" : ", ") + c;
  return t;
}

}  // namespace

std::string_view to_string(ParamKind kind) noexcept { return kKindNames[std::size_t(kind)]; }

std::string keyframe_param(const Params& params) {
  for (const auto& s : params.specs())
    if (s.kind == ParamKind::kKeys) return s.name;
  return {};
}

ParamSpec ParamSpec::number(std::string name, double min, double max, double fallback, std::string help) {
  return ParamSpec{std::move(name), ParamKind::kNumber, std::move(help), min, max, {}, fallback};
}
ParamSpec ParamSpec::integer(std::string name, long min, long max, long fallback, std::string help) {
  return ParamSpec{std::move(name), ParamKind::kInteger, std::move(help), double(min), double(max), {}, fallback};
}
ParamSpec ParamSpec::toggle(std::string name, bool fallback, std::string help) {
  return ParamSpec{std::move(name), ParamKind::kToggle, std::move(help), 0, 1, {}, fallback};
}
ParamSpec ParamSpec::choice(std::string name, std::vector<std::string> choices, std::string fallback,
                            std::string help) {
  return ParamSpec{std::move(name), ParamKind::kChoice, std::move(help), 0, 0, std::move(choices), std::move(fallback)};
}
ParamSpec ParamSpec::color(std::string name, Rgba fallback, std::string help) {
  return ParamSpec{std::move(name), ParamKind::kColor, std::move(help), 0, 1, {}, fallback};
}

ParamSpec ParamSpec::keys(std::string name, long min_count, long max_count, KeyList fallback, std::string help) {
  return ParamSpec{std::move(name), ParamKind::kKeys, std::move(help), double(min_count), double(max_count), {},
                   std::move(fallback)};
}

Params::Params(std::span<const ParamSpec> specs) : specs_(specs.begin(), specs.end()) {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (specs_[i].name == specs_[j].name) throw Error("parameter '" + specs_[i].name + "' is declared twice");
  values_.resize(specs_.size());
  for (const ParamSpec& s : specs_) {
    values_[index(s.name)] = ParamValue(std::in_place_index<0>, 0.0);
    try {
      set(s.name, s.fallback);
    } catch (const Error& e) {
      throw Error(std::string("the default of ") + e.what());
    }
  }
}

std::size_t Params::index(std::string_view name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return i;
  std::string names;
  for (const auto& s : specs_) names += (names.empty() ? "" : ", ") + s.name;
  throw Error("unknown parameter '" + std::string(name) + "' (this demo has: " + (names.empty() ? "none" : names) +
              ")");
}

const ParamSpec& Params::spec(std::string_view name) const { return specs_[index(name)]; }
const ParamValue& Params::value(std::string_view name) const { return values_[index(name)]; }

template <class T>
static const T& typed(const Params& p, std::string_view name, ParamKind kind) {
  const ParamValue& v = p.value(name);
  if (v.index() != std::size_t(kind))
    throw Error("parameter '" + std::string(name) + "' is a " + std::string(to_string(ParamKind(v.index()))) +
                ", not a " + std::string(to_string(kind)));
  return std::get<T>(v);
}

double Params::number(std::string_view name) const { return typed<double>(*this, name, ParamKind::kNumber); }
long Params::integer(std::string_view name) const { return typed<long>(*this, name, ParamKind::kInteger); }
bool Params::toggle(std::string_view name) const { return typed<bool>(*this, name, ParamKind::kToggle); }
const std::string& Params::choice(std::string_view name) const {
  return typed<std::string>(*this, name, ParamKind::kChoice);
}
Rgba Params::color(std::string_view name) const { return typed<Rgba>(*this, name, ParamKind::kColor); }
const KeyList& Params::keys(std::string_view name) const { return typed<KeyList>(*this, name, ParamKind::kKeys); }

void Params::set(std::string_view name, const ParamValue& value) {
  const std::size_t i = index(name);
  const ParamSpec& s = specs_[i];
  const std::string at = "parameter '" + s.name + "'";
  ParamValue v = value;
  if (s.kind == ParamKind::kInteger && v.index() == 0) {
    const double d = std::get<double>(v);
    if (d != std::floor(d) || !std::isfinite(d)) throw Error(at + ": " + format(d) + " is not an integer");
    v = long(d);
  }
  if (v.index() != std::size_t(s.kind))
    throw Error(at + " takes a " + std::string(to_string(s.kind)) + ", not a " +
                std::string(to_string(ParamKind(v.index()))));
  switch (s.kind) {
    case ParamKind::kNumber: {
      const double d = std::get<double>(v);
      if (!(d >= s.min && d <= s.max)) throw Error(at + ": " + format(d) + " is outside " + range_text(s));
      break;
    }
    case ParamKind::kInteger: {
      const long n = std::get<long>(v);
      if (double(n) < s.min || double(n) > s.max)
        throw Error(at + ": " + std::to_string(n) + " is outside " + range_text(s));
      break;
    }
    case ParamKind::kChoice: {
      const std::string& c = std::get<std::string>(v);
      bool found = false;
      for (const auto& x : s.choices) found = found || x == c;
      if (!found) throw Error(at + ": '" + c + "' is not one of " + choices_text(s));
      break;
    }
    case ParamKind::kColor: {
      const Rgba c = std::get<Rgba>(v);
      for (float x : c)
        if (!(x >= 0 && x <= 1)) throw Error(at + ": colour component " + format(x) + " is outside [0, 1]");
      break;
    }
    case ParamKind::kKeys: {
      KeyList& keys = std::get<KeyList>(v);
      if (double(keys.size()) < s.min || double(keys.size()) > s.max)
        throw Error(at + ": " + std::to_string(keys.size()) + " keys, but it takes " + range_text(s));
      for (std::size_t k = 0; k < keys.size(); ++k) {
        Quat<double>& q = keys[k].q;
        const bool finite = std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
        if (!std::isfinite(keys[k].time) || !finite || !(norm(q) > 0))
          throw Error(at + ": key " + std::to_string(k + 1) + " needs a finite time and a non-zero finite quaternion");
        q = normalized(q);
        if (k > 0 && !(keys[k].time > keys[k - 1].time))
          throw Error(at + ": key " + std::to_string(k + 1) + "'s time " + format(keys[k].time) +
                      " does not follow " + format(keys[k - 1].time));
      }
      break;
    }
    case ParamKind::kToggle:
      break;
  }
  values_[i] = std::move(v);
}

void Params::set_text(std::string_view name, std::string_view raw) {
  const ParamSpec& s = spec(name);
  const std::string t = trim(raw);
  const std::string at = "parameter '" + s.name + "'";
  switch (s.kind) {
    case ParamKind::kNumber: {
      double d = 0;
      if (!parse_number(t, d)) throw Error(at + ": '" + t + "' is not a number");
      set(name, d);
      return;
    }
    case ParamKind::kInteger: {
      long n = 0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
      if (ec != std::errc() || end != t.data() + t.size()) throw Error(at + ": '" + t + "' is not an integer");
      set(name, n);
      return;
    }
    case ParamKind::kToggle: {
      if (t == "on" || t == "true" || t == "1" || t == "yes")
        set(name, true);
      else if (t == "off" || t == "false" || t == "0" || t == "no")
        set(name, false);
      else
        throw Error(at + ": '" + t + "' is not on/off (or true/false, yes/no, 1/0)");
      return;
    }
    case ParamKind::kChoice:
      set(name, t);
      return;
    case ParamKind::kKeys: {
      KeyList keys;
      std::string_view rest = t;
      while (!rest.empty()) {
        const std::size_t semi = std::min(rest.find(';'), rest.size());
        const std::string item = trim(rest.substr(0, semi));
        rest.remove_prefix(std::min(rest.size(), semi + 1));
        if (item.empty()) continue;
        const std::size_t colon = item.find(':');
        double v[5] = {};
        bool ok = colon != std::string::npos && parse_number(trim(std::string_view(item).substr(0, colon)), v[0]);
        std::string_view q = std::string_view(item).substr(colon == std::string::npos ? 0 : colon + 1);
        for (int k = 1; ok && k < 5; ++k) {
          const std::size_t comma = std::min(q.find(','), q.size());
          ok = (k < 4 || comma == q.size()) && parse_double(trim(q.substr(0, comma)), v[k]);
          q.remove_prefix(std::min(q.size(), comma + 1));
        }
        if (!ok)
          throw Error(at + ": key " + std::to_string(keys.size() + 1) + " '" + item + "' is not t:w,x,y,z");
        keys.push_back({v[0], Quat<double>{v[1], v[2], v[3], v[4]}});
      }
      set(name, keys);
      return;
    }
    case ParamKind::kColor: {
      Rgba c{{0, 0, 0, 1}};
      if (!t.empty() && t[0] == '#' && (t.size() == 7 || t.size() == 9)) {
        for (std::size_t k = 0; k + 1 < t.size(); k += 2) {
          unsigned byte = 0;
          const auto [end, ec] = std::from_chars(t.data() + 1 + k, t.data() + 3 + k, byte, 16);
          if (ec != std::errc() || end != t.data() + 3 + k) throw Error(at + ": '" + t + "' is not a #rrggbb colour");
          c[k / 2] = float(byte) / 255.0f;
        }
      } else {
        std::size_t k = 0, start = 0;
        for (; k < 4 && start <= t.size(); ++k) {
          const std::size_t comma = std::min(t.find(',', start), t.size());
          double d = 0;
          if (!parse_double(trim(std::string_view(t).substr(start, comma - start)), d))
            throw Error(at + ": '" + t + "' is not a colour (#rrggbb, or r,g,b[,a] in [0, 1])");
          c[k] = float(d);
          start = comma + 1;
        }
        if (k < 3 || start <= t.size())
          throw Error(at + ": '" + t + "' is not a colour (#rrggbb, or r,g,b[,a] in [0, 1])");
      }
      set(name, c);
      return;
    }
  }
}

void Params::assign(std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) throw Error("'" + std::string(assignment) + "' is not NAME=VALUE");
  set_text(trim(assignment.substr(0, eq)), assignment.substr(eq + 1));
}

std::string Params::text(std::string_view name) const {
  const ParamValue& v = value(name);
  switch (ParamKind(v.index())) {
    case ParamKind::kNumber:
      return format(std::get<double>(v));
    case ParamKind::kInteger:
      return std::to_string(std::get<long>(v));
    case ParamKind::kToggle:
      return std::get<bool>(v) ? "on" : "off";
    case ParamKind::kChoice:
      return std::get<std::string>(v);
    case ParamKind::kColor: {
      const Rgba c = std::get<Rgba>(v);
      return format(c[0]) + "," + format(c[1]) + "," + format(c[2]) + "," + format(c[3]);
    }
    case ParamKind::kKeys: {
      std::string out;
      for (const TimedKey& k : std::get<KeyList>(v))
        out += (out.empty() ? "" : ";") + format(k.time) + ":" + format(k.q.w) + "," + format(k.q.x) + "," +
               format(k.q.y) + "," + format(k.q.z);
      return out;
    }
  }
  return {};
}

}  // namespace qv::demos
