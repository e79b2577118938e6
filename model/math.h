// The shader vocabulary (model/vocabulary.def: real, real3, dot, normalize, saturate, mix,
// pow, ...) in C++, so that the reference functions read like their templates. Scalars are `double` here, or
// Interval<F> (interval.h) for the tolerance model; vector functions are written once in
// terms of the scalar ones, the way the Vulkan precision rules define them ("inherited
// from" their expansion).
#pragma once
#include <algorithm>
#include <cmath>

namespace brdfgen::ref {

inline constexpr double PI = 3.14159265358979;  // exactly the literal the shaders use

template <class T>
struct Vec3 {
  T x{}, y{}, z{};
  Vec3() = default;
  Vec3(T a, T b, T c) : x(a), y(b), z(c) {}
};

// ---- scalar vocabulary for double --------------------------------------------------
inline double saturate(double x) { return std::clamp(x, 0.0, 1.0); }
inline double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
inline double max(double a, double b) { return std::fmax(a, b); }
inline double min(double a, double b) { return std::fmin(a, b); }
inline double mix(double a, double b, double t) { return a * (1.0 - t) + b * t; }
inline double rsqrt(double x) { return 1.0 / std::sqrt(x); }
using std::abs;
using std::exp;
using std::exp2;
using std::log;
using std::log2;
using std::pow;
using std::sqrt;

// ---- vectors, for any scalar ----------------------------------------------------------
template <class T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
Vec3<T> operator*(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
template <class T>
Vec3<T> operator/(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x / b.x, a.y / b.y, a.z / b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
// vector-scalar, scalar-vector (the scalar may be a literal)
template <class T, class S>
Vec3<T> operator*(const Vec3<T>& a, const S& s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T, class S>
Vec3<T> operator*(const S& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T, class S>
Vec3<T> operator/(const Vec3<T>& a, const S& s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T, class S>
Vec3<T> operator+(const Vec3<T>& a, const S& s) {
  return {a.x + s, a.y + s, a.z + s};
}
template <class T, class S>
Vec3<T> operator+(const S& s, const Vec3<T>& a) {
  return {s + a.x, s + a.y, s + a.z};
}
template <class T, class S>
Vec3<T> operator-(const Vec3<T>& a, const S& s) {
  return {a.x - s, a.y - s, a.z - s};
}
template <class T, class S>
Vec3<T> operator-(const S& s, const Vec3<T>& a) {
  return {s - a.x, s - a.y, s - a.z};
}

template <class T>
Vec3<T> saturate(const Vec3<T>& a) {
  return {saturate(a.x), saturate(a.y), saturate(a.z)};
}
template <class T>
Vec3<T> abs(const Vec3<T>& a) {
  return {abs(a.x), abs(a.y), abs(a.z)};
}
template <class T, class S>
Vec3<T> mix(const Vec3<T>& a, const Vec3<T>& b, const S& t) {
  return {mix(a.x, b.x, t), mix(a.y, b.y, t), mix(a.z, b.z, t)};
}
// dot: "inherited from multiply and add"
inline double dot(const Vec3<double>& a, const Vec3<double>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// length: "inherited from sqrt(dot(x, x))"; normalize: "inherited from x / length(x)"
template <class T>
T length(const Vec3<T>& a) {
  return sqrt(dot(a, a));
}
template <class T>
Vec3<T> normalize(const Vec3<T>& a) {
  return a / length(a);
}
template <class T>
Vec3<T> reflect(const Vec3<T>& i, const Vec3<T>& n) {
  return i - 2.0 * dot(n, i) * n;
}

}  // namespace brdfgen::ref
