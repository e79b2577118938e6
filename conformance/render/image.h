// Pictures: float images (linear radiance, exactly as the device wrote them), 8-bit
// canvases for display, PNG (libpng) and PFM encoders, the tone mapping, colour maps and
// the 5x7 label font (font.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace brdfgen::render {

// width x height RGB floats, row-major, top row first.
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
  FloatImage() = default;
  FloatImage(int w, int h) : width(w), height(h), rgb(size_t(w) * h * 3, 0.0f) {}
  float* at(int x, int y) { return &rgb[(size_t(y) * width + x) * 3]; }
  const float* at(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
};

// An 8-bit sRGB image for display.
struct Canvas {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  Canvas(int w, int h, Rgb8 background);
  void set(int x, int y, Rgb8 c);
  void fill(int x, int y, int w, int h, Rgb8 c);
  void line(double x0, double y0, double x1, double y1, Rgb8 c, int thickness = 1);
  void blit(const Canvas& from, int x, int y);
};

// The tone mapping every picture names in its caption: exposure, then Reinhard
// x / (1 + x) per channel, then the sRGB transfer function, rounded to 8 bits. NaN and
// inf pixels are drawn magenta (kNonFinite) instead.
inline constexpr std::string_view kToneMapName = "tone map: Reinhard x/(1+x) per channel, sRGB";
Rgb8 toneMap(const float rgb[3], double exposure = 1.0);
Canvas toneMapped(const FloatImage& image, double exposure = 1.0);

inline constexpr Rgb8 kNonFinite{255, 0, 255};
inline constexpr Rgb8 kWhite{235, 235, 235}, kGrey{128, 128, 128}, kBlack{0, 0, 0};
inline constexpr Rgb8 kBackground{24, 24, 28};

// A perceptually ordered ramp (dark blue -> teal -> yellow) for t in [0, 1], clamped.
Rgb8 ramp(double t);

// Encoders (bytes of the file); PFM is the 32-bit float "PF" format, bottom row first
// as the format says, little-endian (scale -1), so values are exact.
std::string encodePng(const Canvas& canvas);
std::string encodePfm(const FloatImage& image);
FloatImage decodePfm(std::string_view bytes);  // throws UserError on a malformed file

// The label font: 5x7 glyphs, 6 pixels apart, at `scale`.
inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;
int textWidth(std::string_view text, int scale = 1);
void drawText(Canvas& canvas, int x, int y, std::string_view text, Rgb8 colour, int scale = 1);

}  // namespace brdfgen::render
