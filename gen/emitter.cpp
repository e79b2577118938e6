#include "gen/emitter.h"

#include <cctype>
#include <set>
#include <stdexcept>

#include "gen/comment.h"
#include "gen/sections.h"
#include "gen/template_store.h"
#include "gen/version.h"
#include "gen/wgsl_declarations.h"
#include "model/error.h"
#include "model/terms.h"

namespace brdfgen {

std::string floatLiteralNeutral(double value);

namespace {

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

const std::set<std::string_view>& termFunctionNames() {
  static const auto names = [] {
    std::set<std::string_view> s;
    for (const TermRow& row : termRows())
      if (!row.templateName.empty()) s.insert(row.templateName);
    return s;
  }();
  return names;
}

bool containsWord(std::string_view text, std::string_view word) {
  for (size_t at = text.find(word); at != text.npos; at = text.find(word, at + 1)) {
    const bool startOk = at == 0 || !isIdentChar(text[at - 1]);
    const bool endOk = at + word.size() >= text.size() || !isIdentChar(text[at + word.size()]);
    if (startOk && endOk) return true;
  }
  return false;
}

std::string templatePath(const TermRow& row) {
  return std::string(info(row.axis).family) + "/" + std::string(row.templateName) + ".tmpl";
}

// Whether a slot is computed: the plan has it and no specialization dropped it.
bool computed(const TermPlan& plan, const Specialization* spec, Slot s) {
  return plan.has(s) && !(spec && spec->dropped[static_cast<size_t>(s)]);
}

// brdf_direct.tmpl's sections are slots (gen/sections.h): a {{#slot}} section is kept when the
// slot is computed, and {{slot}} is its row's expression (or the specialization's).
std::string expandAssembly(std::string_view text, const TermPlan& plan, const VariantKey& key, const Syntax& syntax,
                           const Specialization* spec) {
  auto slotByName = [](std::string_view n) -> Slot {
    for (size_t i = 0; i < kSlotCount; ++i)
      if (name(static_cast<Slot>(i)) == n) return static_cast<Slot>(i);
    throw std::logic_error("brdf_direct.tmpl names unknown slot " + std::string(n));
  };
  auto isOn = [&](std::string_view n) { return computed(plan, spec, slotByName(n)); };
  auto valueOf = [&](std::string_view n) {
    const Slot slot = slotByName(n);
    const TermRow* row = plan[slot];
    if (!computed(plan, spec, slot))
      throw std::logic_error("brdf_direct.tmpl uses slot " + std::string(name(slot)) + " outside its section");
    const auto& replaced = spec ? spec->expressions[static_cast<size_t>(slot)] : std::nullopt;
    std::string expr(replaced ? std::string_view(*replaced) : row->expression);
    // A parameterized value's number enters as the token `param`.
    if (auto p = key[row->axis].param; p && !replaced) {
      std::string lit = "(" + floatLiteralNeutral(*p) + ")";
      for (size_t i = expr.find("param"); i != expr.npos; i = expr.find("param", i + lit.size()))
        expr.replace(i, 5, lit);
    }
    return expr;
  };
  return expandSections(text, isOn, valueOf,
                        [&](std::string_view expanded, std::string_view) { return spell(expanded, syntax); });
}

}  // namespace

std::string_view helperText(Language lang, std::string_view helper) {
  // GLSL ES calls GLSL's helpers (the same words, vocabulary.def's GLSL columns).
  const Language folder = lang == Language::glsl_es ? Language::glsl : lang;
  return templateText("helpers/" + std::string(name(folder)) + "/" + std::string(helper) + ".tmpl");
}

std::string spell(std::string_view neutral, const Syntax& syntax, bool typesOnly) {
  const std::string declared =
      syntax.language() == Language::wgsl && !typesOnly ? wgslDeclarations(neutral) : std::string();
  const std::string_view text = declared.empty() ? neutral : std::string_view(declared);
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  size_t i = 0;
  bool lineStart = true;
  while (i < text.size()) {
    char c = text[i];
    if (lineStart) {
      size_t j = i;
      while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
      if (j < text.size() && text[j] == '#') {  // preprocessor line: verbatim
        size_t end = text.find('\n', j);
        end = end == text.npos ? text.size() : end + 1;
        out += text.substr(i, end - i);
        i = end;
        continue;
      }
    }
    lineStart = false;
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {  // comment: verbatim
      size_t end = text.find('\n', i);
      end = end == text.npos ? text.size() : end;
      out += text.substr(i, end - i);
      i = end;
      continue;
    }
    if (isIdentStart(c)) {
      size_t j = i;
      while (j < text.size() && isIdentChar(text[j])) ++j;
      std::string_view word = text.substr(i, j - i);
      if (typesOnly && !word.starts_with("real"))
        out += word;
      else if (termFunctionNames().count(word))
        out += "brdf_" + std::string(word);
      else
        out += syntax.identifier(word);
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      size_t j = i;
      bool isFloat = false;
      while (j < text.size()) {
        char d = text[j];
        if (std::isdigit(static_cast<unsigned char>(d))) {
          ++j;
        } else if (d == '.') {
          isFloat = true;
          ++j;
        } else if ((d == 'e' || d == 'E') && j + 1 < text.size()) {
          isFloat = true;
          ++j;
          if (text[j] == '+' || text[j] == '-') ++j;
        } else {
          break;
        }
      }
      std::string_view number = text.substr(i, j - i);
      out += isFloat ? syntax.floatLiteral(number) : std::string(number);
      i = j;
      continue;
    }
    if (c == '\n') lineStart = true;
    out += c;
    ++i;
  }
  return out;
}

std::string floatLiteralNeutral(double value) {
  std::string s = formatNumber(value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string floatLiteral(double value, const Syntax& syntax) { return syntax.floatLiteral(floatLiteralNeutral(value)); }

namespace {
// A key's numbers enter the include as literals of the target format: a number that format
// cannot hold would become inf (or a nonzero number 0) in the shader, a different BRDF from the
// key's. Refused at the axis, before anything is emitted.
void requireParamsFit(const VariantKey& key, Precision precision) {
  const bool half = precision == Precision::fp16;
  // The largest finite value and half the smallest subnormal (below it a number rounds to 0).
  const double largest = half ? 65504.0 : 3.4028234663852886e38;
  const double overflow = half ? 65520.0 : 3.4028235677973366e38;  // rounds to inf from here on
  const double zeroBelow = half ? 0x1p-25 : 0x1p-150;
  for (const AxisInfo& a : axes()) {
    const std::optional<double> p = key[a.axis].param;
    if (!p) continue;
    const std::string where = std::string(a.name) + "=" + key[a.axis].value + ":" + formatNumber(*p);
    if (*p >= overflow)
      throw UserError("variant key " + where + ": " + formatNumber(*p) + " is above the " +
                      std::string(name(precision)) + " maximum " + formatNumber(largest) + "; give at most " +
                      formatNumber(largest));
    if (*p > 0 && *p <= zeroBelow)
      throw UserError("variant key " + where + ": " + formatNumber(*p) + " rounds to 0 in " +
                      std::string(name(precision)) + "; give 0 or a number it can hold");
  }
}
}  // namespace

Emitted emitInclude(const VariantKey& requested, const EmitOptions& options) {
  if (!hasPrecision(options.lang, options.precision))
    throw UserError(
        "GLSL ES has no 16-bit arithmetic type (mediump is a precision hint, which llvmpipe evaluates at 32 "
        "bits): use --precision fp32, or --lang glsl for fp16");
  requireParamsFit(requested, options.precision);
  const VariantKey key = resolvedFor(requested, options.precision);  // clamp=auto's number
  const Syntax syntax(options.lang, options.precision);
  const TermPlan plan = planFor(key);
  Emitted result;
  std::string& out = result.text;
  out += "// Generated by brdfgen " + std::string(kVersion) + ". Do not edit: regenerate with\n";
  const Specialization* spec = options.specialization ? &*options.specialization : nullptr;
  // Every header line through lineComment: a scene's path or a preset's name cannot end it.
  out += lineComment("  brdfgen emit " +
                     (spec                         ? spec->command
                      : options.presetName.empty() ? "--variant " + key.str()
                                                   : "--preset " + options.presetName) +
                     " --lang " + std::string(name(options.lang)) + " --precision " +
                     std::string(name(options.precision)));
  out += lineComment("variant: " + key.str());
  for (const std::string& note : derivationNotes(key, options.precision)) out += lineComment(note);
  if (spec) {
    for (const std::string& line : spec->notes) out += lineComment(line);
    for (const std::string& line : spec->entryPoints) out += lineComment(line);
  } else {
    out += "// Entry point: brdf_direct(n, v, l, albedo, roughness, metalness, f0), all " +
           std::string(options.precision == Precision::fp16 ? "16-bit" : "32-bit") + " floats.\n";
  }
  if (options.lang == Language::glsl_es)
    out +=
        "// GLSL ES: #include it after `#version 310 es` (or 300 es) and `precision highp float;` (an ES\n"
        "// fragment shader has no default float precision); it declares none of its own.\n";
  if (syntax.hasPreprocessor()) {
    out += "#ifndef BRDF_DIRECT_INCLUDED\n#define BRDF_DIRECT_INCLUDED\n\n";
  } else {
    out +=
        "// WGSL has no #include: put this text at the top of the module that calls brdf_direct (it\n"
        "// declares only functions and one const, every name prefixed brdf_; no bindings, no entry point).\n\n";
  }
  out += syntax.prelude();

  std::string body;
  std::set<std::string> emitted;
  for (size_t s = 0; s < kSlotCount; ++s) {
    const TermRow* row = plan.rows[s];
    if (!row || row->templateName.empty()) continue;
    // A specialized slot may no longer call its row's function (folded or dropped).
    if (spec && (!computed(plan, spec, static_cast<Slot>(s)) ||
                 (spec->expressions[s] && !containsWord(*spec->expressions[s], row->templateName))))
      continue;
    const std::string path = templatePath(*row);
    if (!emitted.insert(path).second) continue;
    std::string_view text = templateText(path);
    if (spec)
      if (auto own = spec->templates.find(path); own != spec->templates.end()) text = own->second;
    body += "\n" + spell(text, syntax);
    result.templates.push_back(path);
  }
  body += "\n" + expandAssembly(templateText("brdf_direct.tmpl"), plan, key, syntax, spec);
  result.templates.push_back("brdf_direct.tmpl");
  if (spec) {
    body += spec->tail;
    result.templates.insert(result.templates.end(), spec->tailTemplates.begin(), spec->tailTemplates.end());
  }

  // Helpers the body calls, directly or through another helper (each calls only earlier ones).
  const auto helpers = syntax.helpers();
  std::vector<std::string> used(helpers.size());
  std::string callers = body;
  for (size_t i = helpers.size(); i-- > 0;) {
    if (!containsWord(callers, helpers[i])) continue;
    used[i] = spell(helperText(syntax.language(), helpers[i]), syntax, /*typesOnly=*/true);
    callers += used[i];
  }
  for (const auto& text : used) out += text;
  out += syntax.constant("real", "brdf_PI", syntax.floatLiteral("3.14159265358979")) + "\n";
  out += body;
  if (syntax.hasPreprocessor()) out += "\n#endif  // BRDF_DIRECT_INCLUDED\n";
  return result;
}

}  // namespace brdfgen
