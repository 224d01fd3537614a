#pragma once
/// @file
/// 2-D vector and degree helpers in rcssserver's frame: metres, origin at the centre spot, +x toward the right
/// goal, +y toward the bottom touch line; angles in degrees, positive from +x toward +y.

#include <cmath>
#include <numbers>

namespace fs {

inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Normalises an angle in degrees to (-180, 180].
inline double normalize_deg(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0) deg -= 360.0;
  if (deg <= -180.0) deg += 360.0;
  return deg;
}

struct Vector2D {
  double x = 0.0;
  double y = 0.0;

  constexpr Vector2D() = default;
  constexpr Vector2D(double x_, double y_) : x(x_), y(y_) {}

  /// The vector of length `length` at `deg` degrees.
  static Vector2D polar(double length, double deg) {
    return {length * std::cos(deg * kDegToRad), length * std::sin(deg * kDegToRad)};
  }

  constexpr Vector2D operator+(const Vector2D& o) const { return {x + o.x, y + o.y}; }
  constexpr Vector2D operator-(const Vector2D& o) const { return {x - o.x, y - o.y}; }
  constexpr Vector2D operator-() const { return {-x, -y}; }
  constexpr Vector2D operator*(double s) const { return {x * s, y * s}; }
  constexpr Vector2D operator/(double s) const { return {x / s, y / s}; }
  constexpr Vector2D& operator+=(const Vector2D& o) { x += o.x; y += o.y; return *this; }
  constexpr Vector2D& operator-=(const Vector2D& o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vector2D& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vector2D&) const = default;

  constexpr double dot(const Vector2D& o) const { return x * o.x + y * o.y; }
  constexpr double cross(const Vector2D& o) const { return x * o.y - y * o.x; }
  constexpr double length_sq() const { return x * x + y * y; }
  double length() const { return std::hypot(x, y); }
  double dist(const Vector2D& o) const { return (*this - o).length(); }
  /// Direction in degrees, (-180, 180]; 0 for the zero vector.
  double dir_deg() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * kRadToDeg; }
  /// This vector rotated by `deg` degrees.
  Vector2D rotated(double deg) const {
    const double c = std::cos(deg * kDegToRad), s = std::sin(deg * kDegToRad);
    return {x * c - y * s, x * s + y * c};
  }
  /// Same direction, length `len`; the zero vector stays zero.
  Vector2D with_length(double len) const {
    const double l = length();
    return l > 0.0 ? *this * (len / l) : Vector2D{};
  }
};

constexpr Vector2D operator*(double s, const Vector2D& v) { return v * s; }

}  // namespace fs
