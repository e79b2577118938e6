#include "conformance/render/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "conformance/judge/verdict.h"

namespace brdfgen::render {
namespace {

constexpr double kPi = std::numbers::pi;

void caption(Canvas& c, int y, const std::vector<std::string>& lines) {
  for (const auto& line : lines) {
    drawText(c, 6, y, line, kWhite);
    y += 10;
  }
}

// Horizontal colour bar: `stops` colours left to right, with tick labels under it.
void colourBar(Canvas& c, int x, int y, int w, const std::vector<std::string>& ticks, bool logRamp) {
  for (int i = 0; i < w; ++i) c.fill(x + i, y, 1, 10, ramp(double(i) / (w - 1)));
  (void)logRamp;
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int tx = x + static_cast<int>(std::lround(double(k) * (w - 1) / std::max<size_t>(1, ticks.size() - 1)));
    c.fill(tx, y + 10, 1, 3, kWhite);
    drawText(c, std::clamp(tx - textWidth(ticks[k]) / 2, 0, c.width - textWidth(ticks[k])), y + 15, ticks[k], kWhite);
  }
}

}  // namespace

Canvas layoutChart(const SphereChart& chart, const Shaded& shaded, int cell, const std::vector<std::string>& lines,
                   double exposure) {
  const int left = chart.rowLabels.empty() ? 4 : 50, top = 26, bottom = 8 + 10 * static_cast<int>(lines.size() + 1);
  int w = std::max(left + shaded.radiance.width + 4, 8 + textWidth(chart.title));
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  w = std::max(w, 8 + textWidth(fmt::format("{}, exposure {:g}", kToneMapName, exposure)));
  Canvas c(w, top + shaded.radiance.height + bottom + (chart.colLabels.empty() ? 10 : 0), kBackground);
  drawText(c, 6, 4, chart.title, kWhite);
  c.blit(toneMapped(shaded.radiance, exposure), left, top);
  for (int x = 0; x < static_cast<int>(chart.colLabels.size()); ++x) {
    const std::string& s = chart.colLabels[x];
    drawText(c, left + x * cell + (cell - textWidth(s)) / 2, top - 10, s, kWhite);
  }
  for (int y = 0; y < static_cast<int>(chart.rowLabels.size()); ++y)
    drawText(c, 4, top + y * cell + cell / 2 - 3, chart.rowLabels[y], kWhite);
  int y = top + shaded.radiance.height + 3;
  if (chart.colLabels.empty()) {  // each cell's own name under it
    for (int i = 0; i < static_cast<int>(chart.cells.size()); ++i) {
      const std::string& s = chart.cells[i].name;
      const int cx = left + (i % chart.cols) * cell + (cell - textWidth(s)) / 2;
      const int cy = top + (i / chart.cols) * cell + cell - 8;
      drawText(c, std::max(cx, left + (i % chart.cols) * cell), cy, s.substr(0, size_t(cell / kGlyphAdvance)), kWhite);
    }
    y += 4;
  }
  std::vector<std::string> all = lines;
  all.push_back(fmt::format("{}, exposure {:g}", kToneMapName, exposure));
  caption(c, y, all);
  return c;
}

Canvas layoutVersus(const SphereChart& chart, const Shaded& a, const Shaded& b, const FloatImage& diff, int cell,
                    const std::string& nameA, const std::string& nameB, const std::vector<std::string>& lines) {
  const int pw = a.radiance.width, ph = a.radiance.height, gap = 8, top = 26;
  int w = 3 * pw + 4 * gap;
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  const int bottom = 46 + 10 * static_cast<int>(lines.size() + 1);
  Canvas c(w, top + ph + bottom, kBackground);
  c.blit(toneMapped(a.radiance), gap, top);
  c.blit(toneMapped(b.radiance), 2 * gap + pw, top);
  Canvas heat(pw, ph, kBackground);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const size_t p = size_t(y) * pw + x;
      if (!a.hit[p] && !b.hit[p]) continue;
      const float d = diff.at(x, y)[0];
      if (!std::isfinite(d))
        heat.set(x, y, kNonFinite);
      else
        heat.set(x, y, ramp(d <= 0 ? 0.0 : (std::log10(double(d)) + 4.0) / 4.0));
    }
  c.blit(heat, 3 * gap + 2 * pw, top);
  drawText(c, gap, 6, nameA, kWhite);
  drawText(c, 2 * gap + pw, 6, nameB, kWhite);
  drawText(c, 3 * gap + 2 * pw, 6, "relative difference", kWhite);
  (void)chart;
  (void)cell;
  const int barY = top + ph + 6, barX = 3 * gap + 2 * pw, barW = std::max(pw - 70, 60);
  colourBar(c, barX, barY, barW, {"<=1E-4", "1E-3", "1E-2", "0.1", "1"}, true);
  c.fill(barX + barW + 12, barY, 10, 10, kNonFinite);
  drawText(c, barX + barW + 26, barY + 2, "NAN/INF", kWhite);
  double worst = 0;
  size_t nonFinite = 0;
  for (size_t p = 0; p < a.hit.size(); ++p) {
    const float d = diff.rgb[p * 3];
    if (!std::isfinite(d))
      ++nonFinite;
    else
      worst = std::max(worst, double(d));
  }
  std::vector<std::string> all = lines;
  all.push_back(fmt::format("max relative difference {:.3g}, {} NaN/inf pixels; |a-b|/max(|a|,|b|), log scale", worst,
                            nonFinite));
  all.push_back(fmt::format("{}, exposure 1", kToneMapName));
  caption(c, barY + 30, all);
  return c;
}

Canvas layoutLobes(const Lobes& lobes, const std::vector<std::string>& lines, int size) {
  const int top = 22, bottom = 12 + 10 * static_cast<int>(lines.size() + lobes.roughnesses.size() + 1);
  int w = 2 * size + 20;
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  Canvas c(w, top + size + 10 + bottom, kBackground);
  const double cx = c.width / 2.0, cy = top + size, radius = size - 4;
  drawText(c, 6, 6, fmt::format("f_r cos(theta_l) in the plane of incidence, theta_v = {:g} deg", lobes.thetaVDegrees),
           kWhite);
  // polar grid: half circles at 0.25 .. 1 of each curve's peak, rays every 30 degrees
  for (double f : {0.25, 0.5, 0.75, 1.0})
    for (int a = 0; a < 180; ++a) {
      const double t0 = a * kPi / 180, t1 = (a + 1) * kPi / 180;
      c.line(cx - radius * f * std::cos(t0), cy - radius * f * std::sin(t0), cx - radius * f * std::cos(t1),
             cy - radius * f * std::sin(t1), Rgb8{60, 60, 66});
    }
  for (int a = -90; a <= 90; a += 30) {
    const double t = a * kPi / 180;
    c.line(cx, cy, cx + radius * std::sin(t), cy - radius * std::cos(t), Rgb8{60, 60, 66});
  }
  c.line(cx - radius, cy, cx + radius, cy, kGrey);  // the surface
  const double tv = lobes.thetaVDegrees * kPi / 180;
  c.line(cx, cy, cx - radius * std::sin(tv), cy - radius * std::cos(tv), kWhite, 1);  // v
  drawText(c, static_cast<int>(cx - radius * std::sin(tv)) - 10, static_cast<int>(cy - radius * std::cos(tv)) - 10, "V",
           kWhite);
  std::vector<std::string> legend;
  for (size_t r = 0; r < lobes.roughnesses.size(); ++r) {
    const Rgb8 colour = ramp(0.15 + 0.85 * double(r) / std::max<size_t>(1, lobes.roughnesses.size() - 1));
    float peak = 0;
    for (float x : lobes.value[r])
      if (std::isfinite(x)) peak = std::max(peak, x);
    for (size_t s = 0; s + 1 < lobes.thetaL.size(); ++s) {
      const float a = lobes.value[r][s], b = lobes.value[r][s + 1];
      if (!std::isfinite(a) || !std::isfinite(b) || peak <= 0) continue;
      const double ra = radius * a / peak, rb = radius * b / peak;
      const double ta = lobes.thetaL[s], tb = lobes.thetaL[s + 1];
      c.line(cx + ra * std::sin(ta), cy - ra * std::cos(ta), cx + rb * std::sin(tb), cy - rb * std::cos(tb), colour, 2);
    }
    const int ly = top + size + 14 + static_cast<int>(r) * 10;
    c.fill(6, ly, 14, 7, colour);
    drawText(
        c, 26, ly,
        fmt::format("roughness {:.2f}: peak {:.4g} (each curve scaled to its own peak)", lobes.roughnesses[r], peak),
        kWhite);
  }
  caption(c, top + size + 18 + static_cast<int>(lobes.roughnesses.size()) * 10, lines);
  return c;
}

Canvas layoutErrorMap(const ErrorMap& map, const std::vector<std::string>& lines, int scale) {
  const Rgb8 warn{255, 160, 0}, fail{220, 30, 30}, unbounded{110, 110, 110};
  const int side = map.size * scale, left = 50, top = 24;
  const std::string stats =
      fmt::format("{} inside, {} warn, {} fail of {}; colour = |dev - model| / (interval edge - model)", map.pass,
                  map.warn, map.fail, map.units.size());
  int w = std::max(left + side + 150, 8 + textWidth(stats));
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  Canvas c(w, top + side + 40 + 10 * int(lines.size() + 2), kBackground);
  drawText(c, 6, 6, "device error in tolerance units over (theta_v, theta_l)", kWhite);
  for (int y = 0; y < map.size; ++y)
    for (int x = 0; x < map.size; ++x) {
      const size_t p = size_t(y) * map.size + x;
      Rgb8 col = ramp(map.units[p]);
      if (map.unbounded[p]) col = unbounded;
      if (map.verdict[p] == uint8_t(conformance::Verdict::warn)) col = warn;
      if (map.verdict[p] == uint8_t(conformance::Verdict::fail)) col = fail;
      if (map.nonFinite[p] && map.verdict[p] != uint8_t(conformance::Verdict::pass)) col = kNonFinite;
      c.fill(left + x * scale, top + y * scale, scale, scale, col);
    }
  drawText(c, left, top + side + 4, "THETA_V 0 -> 90", kWhite);
  drawText(c, 2, top, "THETA_L", kWhite);
  drawText(c, 2, top + 10, "0", kWhite);
  drawText(c, 2, top + side - 8, "90", kWhite);
  // legend
  const int lx = left + side + 10;
  for (int i = 0; i < 60; ++i) c.fill(lx + i, top, 1, 10, ramp(i / 59.0));
  drawText(c, lx, top + 13, "0   INSIDE   1", kWhite);
  const std::pair<Rgb8, std::string> keys[] = {{warn, fmt::format("WARN {}", map.warn)},
                                               {fail, fmt::format("FAIL {}", map.fail)},
                                               {kNonFinite, "NAN/INF"},
                                               {unbounded, "SPEC: ANY"}};
  int ky = top + 30;
  for (const auto& [col, text] : keys) {
    c.fill(lx, ky, 10, 10, col);
    drawText(c, lx + 14, ky + 2, text, kWhite);
    ky += 14;
  }
  std::vector<std::string> all = lines;
  all.push_back(stats);
  caption(c, top + side + 18, all);
  return c;
}

}  // namespace brdfgen::render
