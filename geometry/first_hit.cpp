#include "geometry/first_hit.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

namespace packbed {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double wrap_2pi(double theta) {
  theta = std::fmod(theta, kTwoPi);
  return theta < 0 ? theta + kTwoPi : theta;
}

// First theta in [0, theta_max] at which f = A + B cos + C sin goes from positive to non-positive.
// With `touching`, f(0) = 0 and only the re-entry counts: f = B (cos - 1) + C sin vanishes again at
// theta = 2 atan2(C, B) (from the half-angle form), entering there when the start moves away (C > 0).
double entering_root_trig(double A, double B, double C, double theta_max, bool touching) {
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (scale == 0) return kNoHit;
  if (touching) {
    if (C <= 1e-12 * scale) return kNoHit;  // tangential or inward start: the caller's active set
    const double theta = 2.0 * std::atan2(C, B);
    return theta <= theta_max ? theta : kNoHit;
  }
  const double f0 = A + B;
  if (f0 <= 0) return C < 0 ? 0.0 : kNoHit;  // starting inside: fire at once only if approaching
  const double R = std::sqrt(B * B + C * C);
  if (R == 0 || A >= R) return kNoHit;  // never reaches zero (A > R) or only touches (A = R)
  const double alpha = std::acos(std::clamp(-A / R, -1.0, 1.0));
  const double theta = wrap_2pi(std::atan2(C, B) + alpha);  // the root where f' = -R sin(.) < 0
  return theta <= theta_max ? theta : kNoHit;
}

}  // namespace

double first_hit_fall_sphere(const Vec3& c0, const Vec3& q, double L) {
  const Vec3 w = c0 - q;
  if (w.z() <= 0) return kNoHit;  // centre level with or below q: the ray moves away
  const double dh2 = w.x() * w.x() + w.y() * w.y();
  const double disc = L * L - dh2;
  if (disc <= 0) return kNoHit;
  const double cc = w.squaredNorm() - L * L;  // product of the two roots
  const double t = cc / (w.z() + std::sqrt(disc));  // smaller root without cancellation
  return t < 0 ? 0.0 : t;
}

double first_hit_fall_wall(const Wall& wall, const Vec3& c0, double r) {
  return std::visit(
      [&](const auto& w) -> double {
        using W = std::decay_t<decltype(w)>;
        if constexpr (std::is_same_v<W, Floor>) {
          return std::max(0.0, c0.z() - r);
        } else if constexpr (std::is_same_v<W, OuterWall>) {
          return kNoHit;
        } else {
          if (c0.z() < w.z_top) return kNoHit;  // beside the wall: only vertical faces below
          double dh = 0.0;  // horizontal distance from the ray to the wall's cross-section
          if constexpr (std::is_same_v<W, Tube>) {
            const double rho = std::sqrt(c0.x() * c0.x() + c0.y() * c0.y());
            dh = rho < w.r_inner ? w.r_inner - rho : (rho > w.r_outer ? rho - w.r_outer : 0.0);
          } else {
            const double cu = std::cos(w.angle), su = std::sin(w.angle);
            const double u = c0.x() * cu + c0.y() * su, v = -c0.x() * su + c0.y() * cu;
            const double du = u < w.r_inner ? w.r_inner - u : (u > w.r_outer ? u - w.r_outer : 0.0);
            const double av = std::abs(v);
            const double dv = av > w.half_thickness ? av - w.half_thickness : 0.0;
            dh = std::sqrt(du * du + dv * dv);
          }
          if (dh >= r) return kNoHit;
          const double z_hit = w.z_top + std::sqrt((r - dh) * (r + dh));
          return std::max(0.0, c0.z() - z_hit);
        }
      },
      wall);
}

double first_sign_change_trig(double A, double B, double C, double theta_max) {
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (scale == 0) return kNoHit;
  const double R = std::sqrt(B * B + C * C);
  if (R == 0 || std::abs(A) >= R) return kNoHit;
  const double phi = std::atan2(C, B), alpha = std::acos(std::clamp(-A / R, -1.0, 1.0));
  const bool zero_start = std::abs(A + B) <= 1e-13 * scale;
  double best = kNoHit;
  for (double root : {wrap_2pi(phi + alpha), wrap_2pi(phi - alpha)}) {
    if (zero_start && (root < 1e-9 || root > kTwoPi - 1e-9)) continue;  // the root at the start
    if (root <= theta_max) best = std::min(best, root);
  }
  return best;
}

double first_hit_circle_sphere(const Circle& path, double theta_max, const Vec3& q, double L,
                               bool touching) {
  const Vec3 w = path.centre - q;
  const double rho = path.radius;
  const double A = w.squaredNorm() + rho * rho - L * L;
  const double B = 2 * rho * w.dot(path.e1), C = 2 * rho * w.dot(path.e2);
  return entering_root_trig(A, B, C, theta_max, touching);
}

double first_hit_circle_plane(const Circle& path, double theta_max, const Vec3& n, double offset,
                              bool touching) {
  const double A = n.dot(path.centre) - offset;
  const double B = path.radius * n.dot(path.e1), C = path.radius * n.dot(path.e2);
  return entering_root_trig(A, B, C, theta_max, touching);
}

}  // namespace packbed
