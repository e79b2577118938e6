#include "gen/scene.h"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "gen/input_file.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen {

std::string_view name(LightType t) {
  switch (t) {
    case LightType::directional: return "directional";
    case LightType::point: return "point";
    case LightType::spot: return "spot";
  }
  return "?";
}

int Scene::count(LightType t) const {
  int n = 0;
  for (const auto& l : lights)
    if (l.type == t) n += l.count;
  return n;
}

int Scene::runtimeCount(LightType t) const {
  int n = 0;
  for (const auto& l : lights)
    if (l.type == t && !l.fixed) n += l.count;
  return n;
}

int Scene::totalLights() const {
  int n = 0;
  for (const auto& l : lights) n += l.count;
  return n;
}

std::vector<LightInstance> orderedLights(const Scene& scene) {
  std::vector<LightInstance> out;
  for (LightType t : {LightType::directional, LightType::point, LightType::spot})
    for (bool fixed : {true, false})
      for (const auto& l : scene.lights)
        if (l.type == t && l.fixed == fixed)
          for (int i = 0; i < l.count; ++i) out.push_back({t, &l, i});
  return out;
}

namespace {

// Every error names the file, the line and the field: "scene.toml:12: lights[1].range: ...".
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw UserError(path_ + ":" + std::to_string(line < 1 ? 1 : line) + ": " + field + ": " + what);
  }
  static int lineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

  static std::string typeName(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      case toml::node_type::date: return "a date";
      case toml::node_type::time: return "a time";
      case toml::node_type::date_time: return "a date-time";
      default: return "nothing";
    }
  }

  double number(const toml::node& n, const std::string& field) const {
    double v = 0;
    if (auto i = n.as_integer())
      v = static_cast<double>(i->get());
    else if (auto f = n.as_floating_point())
      v = f->get();
    else
      fail(lineOf(n), field, "expected a number, got " + typeName(n));
    if (!std::isfinite(v)) fail(lineOf(n), field, "must be a finite number");
    // Every value ends up in a 32-bit float (a brdf_Light field, a literal in the include).
    if (std::fabs(v) > std::numeric_limits<float>::max())
      fail(lineOf(n), field, fmt(v) + " is outside the 32-bit float range (magnitude at most 3.4028235e38)");
    return v;
  }
  double numberIn(const toml::node& n, const std::string& field, double lo, double hi) const {
    const double v = number(n, field);
    if (v < lo || v > hi) fail(lineOf(n), field, fmt(v) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    return v;
  }
  std::string string(const toml::node& n, const std::string& field) const {
    if (auto s = n.as_string()) return s->get();
    fail(lineOf(n), field, "expected a string, got " + typeName(n));
  }
  bool boolean(const toml::node& n, const std::string& field) const {
    if (auto b = n.as_boolean()) return b->get();
    fail(lineOf(n), field, "expected true or false, got " + typeName(n));
  }
  std::array<double, 3> vec3(const toml::node& n, const std::string& field) const {
    const toml::array* a = n.as_array();
    if (!a) fail(lineOf(n), field, "expected an array of 3 numbers, got " + typeName(n));
    if (a->size() != 3) fail(lineOf(n), field, "expected an array of 3 numbers, got " + std::to_string(a->size()));
    std::array<double, 3> v{};
    for (size_t i = 0; i < 3; ++i) v[i] = number(*a->get(i), field + "[" + std::to_string(i) + "]");
    return v;
  }
  const toml::table& table(const toml::node& n, const std::string& field) const {
    if (const toml::table* t = n.as_table()) return *t;
    fail(lineOf(n), field, "expected a table, got " + typeName(n));
  }
  void knownKeys(const toml::table& t, const std::string& prefix, const std::vector<std::string>& keys,
                 const std::string& what) const {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      bool known = false;
      for (const auto& allowed : keys) known = known || allowed == key;
      if (known) continue;
      std::string list;
      for (const auto& allowed : keys) list += (list.empty() ? "" : ", ") + allowed;
      fail(lineOf(v), prefix + key, "unknown key" + what + "; keys are: " + list);
    }
  }
  static std::string fmt(double v) { return formatNumber(v); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

bool isVaries(const toml::node& n) {
  auto s = n.as_string();
  return s && s->get() == "varies";
}

void readMaterial(const Reader& r, const toml::table& t, MaterialFacts& m) {
  r.knownKeys(t, "material.", {"metalness", "roughness", "f0", "diffuse"}, "");
  if (const toml::node* n = t.get("metalness")) {
    m.metalnessLine = Reader::lineOf(*n);
    if (!isVaries(*n)) {
      if (!n->is_number())
        r.fail(m.metalnessLine, "material.metalness",
               "expected a number in [0, 1] or \"varies\", got " + Reader::typeName(*n));
      m.metalness = r.numberIn(*n, "material.metalness", 0, 1);
    }
  }
  if (const toml::node* n = t.get("roughness")) {
    m.roughnessLine = Reader::lineOf(*n);
    m.roughnessGiven = true;
    if (isVaries(*n)) {
      m.roughness = {0, 1};
    } else if (n->is_number()) {
      const double v = r.numberIn(*n, "material.roughness", 0, 1);
      m.roughness = {v, v};
    } else if (const toml::table* range = n->as_table()) {
      r.knownKeys(*range, "material.roughness.", {"min", "max"}, "");
      const toml::node* lo = range->get("min");
      const toml::node* hi = range->get("max");
      if (!lo || !hi)
        r.fail(m.roughnessLine, "material.roughness", "a range needs both min and max: { min = 0.2, max = 1.0 }");
      m.roughness.min = r.numberIn(*lo, "material.roughness.min", 0, 1);
      m.roughness.max = r.numberIn(*hi, "material.roughness.max", 0, 1);
      if (m.roughness.min > m.roughness.max)
        r.fail(m.roughnessLine, "material.roughness",
               "min " + Reader::fmt(m.roughness.min) + " is greater than max " + Reader::fmt(m.roughness.max));
    } else {
      r.fail(m.roughnessLine, "material.roughness",
             "expected a number, { min = .., max = .. } or \"varies\", got " + Reader::typeName(*n));
    }
  }
  if (const toml::node* n = t.get("f0")) {
    m.f0Line = Reader::lineOf(*n);
    if (!isVaries(*n)) {
      if (n->is_number()) {
        const double v = r.numberIn(*n, "material.f0", 0, 1);
        m.f0 = std::array<double, 3>{v, v, v};
      } else if (n->is_array()) {
        auto v = r.vec3(*n, "material.f0");
        for (size_t i = 0; i < 3; ++i)
          if (v[i] < 0 || v[i] > 1)
            r.fail(m.f0Line, "material.f0[" + std::to_string(i) + "]", Reader::fmt(v[i]) + " is outside [0, 1]");
        m.f0 = v;
      } else {
        r.fail(m.f0Line, "material.f0",
               "expected a number, an array of 3 numbers or \"varies\", got " + Reader::typeName(*n));
      }
    }
  }
  if (const toml::node* n = t.get("diffuse")) {
    m.diffuseLine = Reader::lineOf(*n);
    m.diffuse = r.boolean(*n, "material.diffuse");
  }
}

std::array<double, 3> unit(const Reader& r, const toml::node& n, const std::string& field) {
  auto v = r.vec3(n, field);
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 1e-12)) r.fail(Reader::lineOf(n), field, "must not be the zero vector");
  for (double& c : v) c = static_cast<double>(static_cast<float>(c / len));
  return v;
}

// The 32-bit float the engine would store: the fixed values are what a brdf_Light holds.
double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

SceneLight readLight(const Reader& r, const toml::table& t, size_t index) {
  const std::string at = "lights[" + std::to_string(index) + "]";
  SceneLight light;
  light.line = Reader::lineOf(t);
  const toml::node* typeNode = t.get("type");
  if (!typeNode) r.fail(light.line, at + ".type", "missing; use \"directional\", \"point\" or \"spot\"");
  light.line = Reader::lineOf(*typeNode);
  const std::string type = r.string(*typeNode, at + ".type");
  std::vector<std::string> params;
  if (type == "directional") {
    light.type = LightType::directional;
    params = {"direction", "color", "intensity"};
  } else if (type == "point") {
    light.type = LightType::point;
    params = {"position", "color", "intensity", "range"};
  } else if (type == "spot") {
    light.type = LightType::spot;
    params = {"position", "direction", "color", "intensity", "range", "cos_inner", "cos_outer"};
  } else {
    r.fail(light.line, at + ".type", "unknown light type '" + type + "'; use \"directional\", \"point\" or \"spot\"");
  }
  std::vector<std::string> keys = {"type", "count"};
  keys.insert(keys.end(), params.begin(), params.end());
  r.knownKeys(t, at + ".", keys, " for a " + type + " light");

  std::vector<std::string> given, missing;
  for (const auto& p : params) (t.get(p) ? given : missing).push_back(p);
  if (!given.empty() && !missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    r.fail(Reader::lineOf(*t.get(given.front())), at + "." + missing.front(),
           "missing: a light with fixed parameters gives all of them (missing " + list +
               "), or none to pass it at run time");
  }
  light.fixed = missing.empty();
  if (const toml::node* n = t.get("count")) {
    if (light.fixed)
      r.fail(Reader::lineOf(*n), at + ".count",
             "a light with fixed parameters is one light; repeat the [[lights]] table for another");
    const auto* i = n->as_integer();
    if (!i) r.fail(Reader::lineOf(*n), at + ".count", "expected an integer, got " + Reader::typeName(*n));
    if (i->get() < 1 || i->get() > 64)
      r.fail(Reader::lineOf(*n), at + ".count", std::to_string(i->get()) + " is outside [1, 64]");
    light.count = static_cast<int>(i->get());
  }
  if (!light.fixed) return light;

  if (light.type != LightType::point) light.direction = unit(r, *t.get("direction"), at + ".direction");
  if (light.type != LightType::directional) {
    light.position = r.vec3(*t.get("position"), at + ".position");
    for (double& c : light.position) c = f32(c);
    light.range = f32(r.number(*t.get("range"), at + ".range"));
    if (!(light.range > 0))
      r.fail(Reader::lineOf(*t.get("range")), at + ".range", "must be > 0, got " + Reader::fmt(light.range));
  }
  light.color = r.vec3(*t.get("color"), at + ".color");
  for (size_t i = 0; i < 3; ++i) {
    if (light.color[i] < 0)
      r.fail(Reader::lineOf(*t.get("color")), at + ".color[" + std::to_string(i) + "]",
             "must be >= 0, got " + Reader::fmt(light.color[i]));
    light.color[i] = f32(light.color[i]);
  }
  light.intensity = f32(r.number(*t.get("intensity"), at + ".intensity"));
  if (light.intensity < 0)
    r.fail(Reader::lineOf(*t.get("intensity")), at + ".intensity", "must be >= 0, got " + Reader::fmt(light.intensity));
  if (light.type == LightType::spot) {
    light.cosInner = f32(r.numberIn(*t.get("cos_inner"), at + ".cos_inner", -1, 1));
    light.cosOuter = f32(r.numberIn(*t.get("cos_outer"), at + ".cos_outer", -1, 1));
    if (light.cosInner < light.cosOuter)
      r.fail(Reader::lineOf(*t.get("cos_inner")), at + ".cos_inner",
             "the inner cone is wider than the outer cone (cos_inner " + Reader::fmt(light.cosInner) + " < cos_outer " +
                 Reader::fmt(light.cosOuter) + "); cos_inner must be >= cos_outer");
  }
  return light;
}

// toml++ parses dotted keys and nested arrays / inline tables recursively: text deep
// enough overflows the stack (50 000 dotted key parts did). Scanned before parsing, outside
// strings and comments: at most kMaxDots dots on a line (a key cannot span lines) and
// kMaxNesting open brackets and braces.
constexpr int kMaxDots = 256, kMaxNesting = 128;
void checkDepth(std::string_view t, const Reader& r) {
  int line = 1, dots = 0, nesting = 0;
  size_t i = 0;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '\n') {
      ++line;
      dots = 0;
      ++i;
    } else if (c == '#') {
      while (i < t.size() && t[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const std::string_view quotes = c == '"' ? "\"\"\"" : "'''";
      const bool multi = t.substr(i, 3) == quotes;
      i += multi ? 3 : 1;
      while (i < t.size()) {
        if (c == '"' && t[i] == '\\') {
          if (i + 1 < t.size() && t[i + 1] == '\n') ++line;
          i += 2;
          continue;
        }
        if (t[i] == '\n') {
          ++line;
          if (!multi) break;  // an unterminated string: toml++ reports it
        }
        if (multi ? t.substr(i, 3) == quotes : t[i] == c) {
          i += multi ? 3 : 1;
          break;
        }
        ++i;
      }
    } else {
      if (c == '.' && ++dots > kMaxDots)
        r.fail(line, "syntax",
               "more than " + std::to_string(kMaxDots) + " dots on one line; a dotted key has at most " +
                   std::to_string(kMaxDots) + " parts");
      if ((c == '[' || c == '{') && ++nesting > kMaxNesting)
        r.fail(line, "syntax", "arrays and tables nested more than " + std::to_string(kMaxNesting) + " deep");
      if ((c == ']' || c == '}') && nesting > 0) --nesting;
      ++i;
    }
  }
}

}  // namespace

Scene parseScene(std::string_view text, const std::string& path) {
  const Reader r(path);
  checkDepth(text, r);
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    r.fail(static_cast<int>(e.source().begin.line), "syntax", std::string(e.description()));
  }
  Scene scene;
  scene.path = path;
  r.knownKeys(doc, "", {"description", "preset", "variant", "lang", "precision", "material", "lights"}, "");
  if (const toml::node* n = doc.get("description")) r.string(*n, "description");

  const toml::node* preset = doc.get("preset");
  const toml::node* variant = doc.get("variant");
  if (preset && variant) r.fail(Reader::lineOf(*variant), "variant", "give preset or variant, not both");
  if (!preset && !variant)
    r.fail(1, "preset", "the scene names no BRDF; add preset = \"lecture\" or variant = \"<key>\" (see brdfgen list)");
  try {
    if (preset) {
      scene.variantLine = Reader::lineOf(*preset);
      scene.presetName = r.string(*preset, "preset");
      scene.key = presetKey(scene.presetName);
    } else {
      scene.variantLine = Reader::lineOf(*variant);
      scene.key = VariantKey::parse(r.string(*variant, "variant"));
      requireValid(scene.key);
    }
  } catch (const UserError& e) {
    const std::string what = e.what();
    if (what.starts_with(path + ":")) throw;
    r.fail(scene.variantLine, preset ? "preset" : "variant", what);
  }
  if (const toml::node* n = doc.get("lang")) {
    scene.langLine = Reader::lineOf(*n);
    const std::string s = r.string(*n, "lang");
    if (s != "glsl" && s != "hlsl")
      r.fail(scene.langLine, "lang", "unknown language '" + s + "'; use one of: glsl, hlsl");
    scene.lang = parseLanguage(s);
  }
  if (const toml::node* n = doc.get("precision")) {
    scene.precisionLine = Reader::lineOf(*n);
    const std::string s = r.string(*n, "precision");
    if (s != "fp32" && s != "fp16")
      r.fail(scene.precisionLine, "precision", "unknown precision '" + s + "'; use one of: fp32, fp16");
    scene.precision = parsePrecision(s);
  }
  if (const toml::node* n = doc.get("material")) readMaterial(r, r.table(*n, "material"), scene.material);

  const toml::node* lights = doc.get("lights");
  if (!lights) r.fail(1, "lights", "the scene has no lights; add a [[lights]] table (docs/scenes.md)");
  const toml::array* list = lights->as_array();
  if (!list) r.fail(Reader::lineOf(*lights), "lights", "expected [[lights]] tables, got " + Reader::typeName(*lights));
  if (list->empty())
    r.fail(Reader::lineOf(*lights), "lights", "the scene has no lights; add a [[lights]] table (docs/scenes.md)");
  for (size_t i = 0; i < list->size(); ++i) {
    const toml::node& item = *list->get(i);
    scene.lights.push_back(readLight(r, r.table(item, "lights[" + std::to_string(i) + "]"), i));
  }
  if (scene.totalLights() > 64)
    r.fail(Reader::lineOf(*lights), "lights", std::to_string(scene.totalLights()) + " lights; a scene has at most 64");
  return scene;
}

Scene loadScene(const std::string& path) { return parseScene(readInputFile(path, InputKind::scene), path); }

std::string describe(const Scene& s) {
  std::string out;
  for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
    const int fixed = s.count(t) - s.runtimeCount(t), runtime = s.runtimeCount(t);
    auto add = [&](int n, const char* how) {
      if (n == 0) return;
      out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + std::string(name(t)) +
             (n == 1 ? " light" : " lights") + " (" + how + ")";
    };
    add(fixed, "fixed");
    add(runtime, "run time");
  }
  const MaterialFacts& m = s.material;
  out += "; metalness " + (m.metalness ? formatNumber(*m.metalness) : std::string("varies"));
  out += ", roughness " + (m.roughness.constant()
                               ? formatNumber(m.roughness.min)
                               : "in [" + formatNumber(m.roughness.min) + ", " + formatNumber(m.roughness.max) + "]");
  out += ", f0 " + (m.f0 ? "(" + formatNumber((*m.f0)[0]) + ", " + formatNumber((*m.f0)[1]) + ", " +
                               formatNumber((*m.f0)[2]) + ")"
                         : std::string("varies"));
  out += m.diffuse ? ", diffuse on" : ", diffuse off (black albedo)";
  return out;
}

}  // namespace brdfgen
