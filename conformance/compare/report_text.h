// Number and text spellings shared by compare's reports (report.cpp, error_chart.cpp).
#pragma once
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace brdfgen::compare {

// Three significant digits; "nan", "inf", "-inf" spelled out.
inline std::string g3(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  return fmt::format("{:.3g}", x);
}

// Text escaped for XML and SVG.
inline std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace brdfgen::compare
