// error-vs-time.svg: model error (log scale) against relative run time, the Pareto front
// drawn and labelled, presets named. Hand-written SVG, no libraries.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "conformance/compare/report.h"
#include "conformance/compare/report_text.h"

namespace brdfgen::compare {

std::string toSvg(const CompareResult& r) {
  constexpr double W = 720, H = 500, left = 80, right = 90, top = 50, bottom = 60;
  constexpr double kMinError = 1e-9;  // a variant with no model error sits on this floor
  const double pw = W - left - right, ph = H - top - bottom;
  std::vector<double> xs, ys;
  for (const auto& v : r.variants) {
    xs.push_back(v.timing.relative);
    ys.push_back(std::max(modelErrorMetric(v), kMinError));
  }
  double xlo = *std::min_element(xs.begin(), xs.end()), xhi = *std::max_element(xs.begin(), xs.end());
  for (const auto& v : r.variants) {  // room for the quartile bars
    xlo = std::min(xlo, v.timing.relativeQ1);
    xhi = std::max(xhi, v.timing.relativeQ3);
  }
  const double pad = std::max((xhi - xlo) * 0.1, 0.05 * std::max(xhi, 1e-9));
  xlo = std::max(0.0, xlo - pad);
  xhi += pad;
  double ylo = std::floor(std::log10(*std::min_element(ys.begin(), ys.end())));
  double yhi = std::ceil(std::log10(*std::max_element(ys.begin(), ys.end())));
  if (yhi - ylo < 1) {
    ylo -= 0.5;
    yhi += 0.5;
  }
  auto X = [&](double x) { return left + (x - xlo) / (xhi - xlo) * pw; };
  auto Y = [&](double y) { return top + (yhi - std::log10(y)) / (yhi - ylo) * ph; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<style>.axis{{stroke:#333;stroke-width:1}} .grid{{stroke:#ddd;stroke-width:1}} "
      ".pareto{{fill:none;stroke:#c0392b;stroke-width:2;stroke-dasharray:6 3}} .variant{{fill:#2c6fbb}} "
      ".variant.front{{fill:#c0392b}} .variant.other{{fill:#999}} .spread{{stroke:#888;stroke-width:1.5}}</style>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" font-size=\"14\" font-weight=\"bold\">Model error vs run time ({3}, {4})</text>\n"
      "<text x=\"{2}\" y=\"38\" font-size=\"11\" fill=\"#555\">{5}</text>\n",
      W, H, left, r.lang, r.precision, xml(r.device.name + " — " + r.device.driverInfo));

  // Grid and ticks: y at each decade, x at a 1-2-5 step.
  for (int e = static_cast<int>(std::ceil(ylo)); e <= static_cast<int>(std::floor(yhi)); ++e) {
    const double y = Y(std::pow(10.0, e));
    svg += fmt::format("<line class=\"grid\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", left, y,
                       left + pw, y);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">1e{}</text>\n", left - 6, y + 4, e);
  }
  const double raw = (xhi - xlo) / 6, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 2 ? mag : raw / mag < 5 ? 2 * mag : 5 * mag;
  for (double x = std::ceil(xlo / step) * step; x <= xhi + 1e-12; x += step) {
    svg += fmt::format("<line class=\"grid\" x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\"/>\n", X(x),
                       top, top + ph);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", X(x), top + ph + 16,
                       std::round(x / step) * step);
  }
  svg += fmt::format("<rect class=\"axis\" fill=\"none\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n", left, top,
                     pw, ph);
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">run time relative to {} ({}, median "
      "over rounds; bars: Q1-Q3)</text>\n",
      left + pw / 2, H - 18, xml(r.variants[r.baseline].variant.label),
      r.clock == RankClock::cpu ? "CPU time" : "device time");
  svg += fmt::format(
      "<text transform=\"translate(18,{:.1f}) rotate(-90)\" text-anchor=\"middle\">model error (mean "
      "relative, {} vectors, log)</text>\n",
      top + ph / 2, xml(r.variants.front().model.totalHeadline().category));

  // The front, then the points on top of it.
  std::vector<std::pair<double, double>> points;
  for (size_t i = 0; i < xs.size(); ++i) points.emplace_back(xs[i], ys[i]);
  const auto front = paretoFront(points);
  std::string poly;
  for (size_t i : front) poly += fmt::format("{:.1f},{:.1f} ", X(xs[i]), Y(ys[i]));
  if (!poly.empty()) poly.pop_back();
  svg += fmt::format("<polyline class=\"pareto\" points=\"{}\"/>\n", poly);
  const size_t last = front.back();
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#c0392b\" font-style=\"italic\">Pareto front</text>\n",
                     X(xs[last]) + 8, Y(ys[last]) + 18);
  for (size_t i = 0; i < r.variants.size(); ++i) {
    const auto& v = r.variants[i];
    const bool onFront = std::find(front.begin(), front.end(), i) != front.end();
    const std::string cls = onFront ? "variant front" : v.variant.preset ? "variant" : "variant other";
    svg += fmt::format("<line class=\"spread\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n",
                       X(v.timing.relativeQ1), Y(ys[i]), X(v.timing.relativeQ3), Y(ys[i]));
    svg += fmt::format(
        "<circle class=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\"><title>{}: run time {:.3f}, model error "
        "{}</title></circle>\n",
        cls, X(xs[i]), Y(ys[i]), v.variant.preset || onFront ? 5 : 3, xml(v.variant.label), xs[i],
        g3(modelErrorMetric(v)));
    if (v.variant.preset || onFront)
      svg +=
          fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", X(xs[i]) + 7, Y(ys[i]) - 7, xml(v.variant.label));
  }
  return svg + "</svg>\n";
}

}  // namespace brdfgen::compare
