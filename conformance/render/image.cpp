#include "conformance/render/image.h"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "model/error.h"

namespace brdfgen::render {

Canvas::Canvas(int w, int h, Rgb8 bg) : width(w), height(h), rgb(size_t(w) * h * 3) {
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    rgb[i * 3] = bg.r;
    rgb[i * 3 + 1] = bg.g;
    rgb[i * 3 + 2] = bg.b;
  }
}

void Canvas::set(int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  uint8_t* p = &rgb[(size_t(y) * width + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void Canvas::fill(int x, int y, int w, int h, Rgb8 c) {
  for (int j = std::max(0, y); j < std::min(height, y + h); ++j)
    for (int i = std::max(0, x); i < std::min(width, x + w); ++i) set(i, j, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb8 c, int thickness) {
  const double len = std::max(std::fabs(x1 - x0), std::fabs(y1 - y0));
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  const int half = thickness / 2;
  for (int s = 0; s <= steps; ++s) {
    const double t = double(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t)),
              y = static_cast<int>(std::lround(y0 + (y1 - y0) * t));
    fill(x - half, y - half, thickness, thickness, c);
  }
}

void Canvas::blit(const Canvas& from, int x, int y) {
  for (int j = 0; j < from.height; ++j)
    for (int i = 0; i < from.width; ++i) {
      const uint8_t* p = &from.rgb[(size_t(j) * from.width + i) * 3];
      set(x + i, y + j, {p[0], p[1], p[2]});
    }
}

namespace {
uint8_t srgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}
}  // namespace

Rgb8 toneMap(const float rgb[3], double exposure) {
  if (!std::isfinite(rgb[0]) || !std::isfinite(rgb[1]) || !std::isfinite(rgb[2])) return kNonFinite;
  uint8_t out[3];
  for (int c = 0; c < 3; ++c) {
    const double x = std::max(0.0, double(rgb[c]) * exposure);
    out[c] = srgb8(x / (1.0 + x));
  }
  return {out[0], out[1], out[2]};
}

Canvas toneMapped(const FloatImage& image, double exposure) {
  Canvas c(image.width, image.height, kBlack);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) c.set(x, y, toneMap(image.at(x, y), exposure));
  return c;
}

Rgb8 ramp(double t) {
  // Piecewise-linear through five stops of a viridis-like ramp.
  static constexpr double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  if (!(t >= 0)) t = 0;  // NaN too
  t = std::min(t, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  const auto mix = [&](int c) {
    return static_cast<uint8_t>(std::lround(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f));
  };
  return {mix(0), mix(1), mix(2)};
}

namespace {
void pngWrite(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void pngFlush(png_structp) {}
[[noreturn]] void pngError(png_structp, png_const_charp message) {
  throw std::runtime_error(std::string("libpng: ") + message);
}
void pngWarning(png_structp, png_const_charp) {}
}  // namespace

std::string encodePng(const Canvas& canvas) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
  if (!png) throw std::runtime_error("libpng: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: png_create_info_struct failed");
  }
  try {
    png_set_write_fn(png, &out, pngWrite, pngFlush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(canvas.width), static_cast<png_uint_32>(canvas.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 9);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);  // no time chunk: the bytes are deterministic
    png_write_info(png, info);
    for (int y = 0; y < canvas.height; ++y)
      png_write_row(png, const_cast<png_bytep>(&canvas.rgb[size_t(y) * canvas.width * 3]));
    png_write_end(png, nullptr);
  } catch (...) {
    png_destroy_write_struct(&png, &info);
    throw;
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string encodePfm(const FloatImage& image) {
  std::string out = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  const size_t header = out.size(), row = size_t(image.width) * 3 * sizeof(float);
  out.resize(header + row * image.height);
  for (int y = 0; y < image.height; ++y)  // bottom row first
    std::memcpy(&out[header + row * (image.height - 1 - y)], image.at(0, y), row);
  static_assert(std::endian::native == std::endian::little, "PFM with scale -1 is little-endian");
  return out;
}

FloatImage decodePfm(std::string_view bytes) {
  const auto bad = [] { return UserError("not a little-endian colour PFM (PF, width height, -1.0)"); };
  size_t at = 0;
  const auto token = [&]() {
    while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    const size_t start = at;
    while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    return std::string(bytes.substr(start, at - start));
  };
  if (token() != "PF") throw bad();
  int w = 0, h = 0;
  try {
    w = std::stoi(token());
    h = std::stoi(token());
    if (std::stod(token()) >= 0) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  ++at;  // the one whitespace byte after the scale
  if (w <= 0 || h <= 0 || bytes.size() - at != size_t(w) * h * 3 * sizeof(float)) throw bad();
  FloatImage img(w, h);
  const size_t row = size_t(w) * 3 * sizeof(float);
  for (int y = 0; y < h; ++y) std::memcpy(img.at(0, y), bytes.data() + at + row * (h - 1 - y), row);
  return img;
}

}  // namespace brdfgen::render
