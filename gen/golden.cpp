#include "gen/golden.h"

#include <algorithm>
#include <cctype>

#include "gen/emitter.h"
#include "model/presets.h"

namespace brdfgen {

namespace {

constexpr Precision kPrecisions[] = {Precision::fp32, Precision::fp16};

// Lines without their '\n'; a text ending in '\n' ends with an empty line, so a missing final
// newline is a difference too.
std::vector<std::string_view> lines(std::string_view text) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  for (;;) {
    size_t end = text.find('\n', pos);
    if (end == text.npos) {
      out.push_back(text.substr(pos));
      return out;
    }
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
}

}  // namespace

std::string goldenFileName(std::string_view preset, Language lang, Precision precision) {
  const std::string l(name(lang));
  return std::string(preset) + "." + l + "." + std::string(name(precision)) + "." + l;
}

std::vector<GoldenFile> goldenFiles() {
  std::vector<GoldenFile> out;
  for (const Preset& p : presets())
    for (Language l : kLanguages)
      for (Precision x : kPrecisions)
        if (hasPrecision(l, x)) out.push_back({goldenFileName(p.name, l, x), std::string(p.name), l, x});
  return out;
}

std::optional<std::string> goldenPresetOf(std::string_view fileName) {
  for (Language l : kLanguages)
    for (Precision x : kPrecisions) {
      const std::string suffix = goldenFileName("", l, x);  // ".glsl.fp32.glsl"
      if (fileName.size() <= suffix.size() || !fileName.ends_with(suffix)) continue;
      std::string_view preset = fileName.substr(0, fileName.size() - suffix.size());
      const bool ok = std::all_of(preset.begin(), preset.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
      if (ok) return std::string(preset);
    }
  return std::nullopt;
}

std::string goldenText(const GoldenFile& file) {
  return emitInclude(presetKey(file.presetName), {file.lang, file.precision, file.presetName}).text;
}

std::optional<FirstDifference> firstDifference(std::string_view expected, std::string_view actual) {
  if (expected == actual) return std::nullopt;
  const auto a = lines(expected), b = lines(actual);
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  auto at = [](const std::vector<std::string_view>& v, size_t k) {
    return k < v.size() ? std::string(v[k]) : std::string("<end of file>");
  };
  return FirstDifference{i + 1, at(a, i), at(b, i)};
}

std::string diffExcerpt(std::string_view expected, std::string_view actual, std::string_view expectedName,
                        std::string_view actualName, size_t maxLines) {
  if (expected == actual) return "";
  const auto a = lines(expected), b = lines(actual);
  size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  // The first hunk ends where the texts agree again for kSync lines (or both end): the
  // nearest such point within kWindow lines of each side. Failing that, at the common suffix.
  constexpr size_t kContext = 3, kSync = 3, kWindow = 200;
  auto inSync = [&](size_t i, size_t j) {
    for (size_t k = 0; k < kSync; ++k) {
      if (i + k == a.size() || j + k == b.size()) return i + k == a.size() && j + k == b.size();
      if (a[i + k] != b[j + k]) return false;
    }
    return true;
  };
  size_t aEnd = 0, bEnd = 0;
  bool found = false;
  for (size_t d = 1; d <= 2 * kWindow && !found; ++d)
    for (size_t di = d > kWindow ? d - kWindow : 0; di <= std::min(d, kWindow) && !found; ++di) {
      const size_t i = prefix + di, j = prefix + d - di;
      if (i <= a.size() && j <= b.size() && inSync(i, j)) {
        aEnd = i;
        bEnd = j;
        found = true;
      }
    }
  if (!found) {
    size_t suffix = 0;
    while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
           a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
      ++suffix;
    aEnd = a.size() - suffix;
    bEnd = b.size() - suffix;
  }
  size_t after = 0;  // context lines after the hunk: equal on both sides
  while (after < kContext && aEnd + after < a.size() && bEnd + after < b.size() && a[aEnd + after] == b[bEnd + after])
    ++after;
  const size_t from = prefix > kContext ? prefix - kContext : 0;
  std::string out = "--- " + std::string(expectedName) + "\n+++ " + std::string(actualName) + "\n";
  out += "@@ -" + std::to_string(from + 1) + "," + std::to_string(aEnd + after - from) + " +" +
         std::to_string(from + 1) + "," + std::to_string(bEnd + after - from) + " @@\n";
  for (size_t k = from; k < prefix; ++k) out += " " + std::string(a[k]) + "\n";
  auto changed = [&](const std::vector<std::string_view>& v, size_t end, char sign) {
    for (size_t k = prefix; k < end && k < prefix + maxLines; ++k) out += sign + std::string(v[k]) + "\n";
    if (end - prefix > maxLines)
      out += sign + std::string("... ") + std::to_string(end - prefix - maxLines) + " more\n";
  };
  changed(a, aEnd, '-');
  changed(b, bEnd, '+');
  for (size_t k = aEnd; k < aEnd + after; ++k) out += " " + std::string(a[k]) + "\n";
  const bool restEqual = a.size() - aEnd == b.size() - bEnd && std::equal(a.begin() + aEnd, a.end(), b.begin() + bEnd);
  if (!restEqual) out += "(more differences after line " + std::to_string(aEnd + after) + " not shown)\n";
  return out;
}

}  // namespace brdfgen
