#pragma once
/** @file
 * @brief DimTraits<Dim>: everything in core that differs between discs (2D)
 * and spheres (3D) goes through here.
 *
 * Axes follow the paper: x is stream-wise, y is vertical (normal to the
 * base), z is span-wise (3D only). The base plane is spanned by the
 * *lateral* axes, x (2D) or x and z (3D); those are the periodic ones.
 */
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <numbers>

namespace dem {

template <int Dim>
struct DimTraits;

template <>
struct DimTraits<2> {
  using Vec = Eigen::Vector2d;
  /// Coordinates in the base plane (the x axis).
  using Lateral = Eigen::Matrix<double, 1, 1>;
  static constexpr int n_lateral = 1;
  static constexpr std::array<int, 1> lateral_axes{0};
  static constexpr int vertical_axis = 1;
  static constexpr const char* name = "2D";
  /// Area of a disc of diameter d (the "volume" of a particle in 2D).
  static constexpr double particle_volume(double d) { return std::numbers::pi * d * d / 4.0; }
  /// Measure of the projection of a particle on the base line: its diameter.
  static constexpr double particle_shadow(double d) { return d; }

  /// Angular velocity and torque: one component, about z.
  using Omega = double;
  static Omega zero_omega() { return 0.0; }
  /// omega x r for omega along z.
  static Vec cross(Omega w, const Vec& r) { return Vec(-w * r.y(), w * r.x()); }
  /// r x f, the z component.
  static Omega cross(const Vec& r, const Vec& f) { return r.x() * f.y() - r.y() * f.x(); }
  static double squared_norm(Omega w) { return w * w; }
};

template <>
struct DimTraits<3> {
  using Vec = Eigen::Vector3d;
  /// Coordinates in the base plane (x, z).
  using Lateral = Eigen::Vector2d;
  static constexpr int n_lateral = 2;
  static constexpr std::array<int, 2> lateral_axes{0, 2};
  static constexpr int vertical_axis = 1;
  static constexpr const char* name = "3D";
  /// Volume of a sphere of diameter d.
  static constexpr double particle_volume(double d) {
    return std::numbers::pi * d * d * d / 6.0;
  }
  /// Area of the great circle, the projection of a sphere on the base plane.
  static constexpr double particle_shadow(double d) { return std::numbers::pi * d * d / 4.0; }

  /// Angular velocity and torque: a vector.
  using Omega = Eigen::Vector3d;
  static Omega zero_omega() { return Omega::Zero(); }
  static Vec cross(const Omega& w, const Vec& r) { return w.cross(r); }
  static double squared_norm(const Omega& w) { return w.squaredNorm(); }
};

}  // namespace dem
