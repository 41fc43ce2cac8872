#include "couple/viscous_crossflow.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numbers>
#include <utility>

#include "couple/error.hpp"
#include "format.hpp"

namespace couple {
namespace {

using detail::FormatG;

struct Node {
  double x, y;
};

// Table 1 of docs/viscous-crossflow.md: eta against l/d, Jorgensen's (1977) curve as digitised.
constexpr std::array<Node, 19> kEta{{{1.46, 0.557},
                                     {2.48, 0.579},
                                     {3.16, 0.595},
                                     {4.14, 0.613},
                                     {5.48, 0.632},
                                     {6.15, 0.640},
                                     {7.20, 0.654},
                                     {8.17, 0.666},
                                     {9.27, 0.674},
                                     {10.51, 0.687},
                                     {12.19, 0.702},
                                     {13.95, 0.717},
                                     {15.99, 0.729},
                                     {18.04, 0.740},
                                     {20.48, 0.755},
                                     {24.94, 0.775},
                                     {30.08, 0.793},
                                     {35.26, 0.806},
                                     {39.24, 0.814}}};

// Table 2: C_dc against M_c, subcritical crossflow Reynolds number (Jorgensen 1977 fig. 1), our
// fairing through the digitised points (docs/viscous-crossflow.md 2).
constexpr std::array<Node, 25> kCdcMach{
    {{0.0, 1.20},  {0.2, 1.20},  {0.3, 1.23},  {0.4, 1.27},   {0.5, 1.32},
     {0.6, 1.45},  {0.7, 1.56},  {0.8, 1.56},  {0.85, 1.58},  {0.9, 1.80},
     {0.95, 2.10}, {1.0, 2.02},  {1.1, 1.79},  {1.2, 1.67},   {1.3, 1.56},
     {1.5, 1.53},  {1.75, 1.46}, {2.0, 1.42},  {2.5, 1.36},   {3.0, 1.34},
     {3.5, 1.316}, {4.0, 1.295}, {4.5, 1.280}, {4.78, 1.275}, {1e9, 1.275}}};
constexpr double kMachTableEnd = 4.78;

// Table 3: the incompressible cylinder's C_d against log10(Re) through the drag crisis (values
// read off the digitised textbook curve, the top end from Roshko 1961), over its subcritical 1.2.
constexpr std::array<Node, 9> kCdReynolds{{{5.30, 1.20},
                                           {5.50, 1.00},
                                           {5.55, 0.70},
                                           {5.58, 0.49},
                                           {5.64, 0.30},
                                           {6.10, 0.33},
                                           {6.32, 0.56},
                                           {6.54, 0.70},
                                           {99.0, 0.70}}};
constexpr double kSubcriticalCd = 1.2;
// M_c below which the Reynolds factor applies fully, and above which it is gone (our fade).
constexpr double kReynoldsFadeStart = 0.3, kReynoldsFadeEnd = 0.5;

template <std::size_t N>
double Lookup(const std::array<Node, N>& t, double x) {
  if (x <= t.front().x) return t.front().y;
  if (x >= t.back().x) return t.back().y;
  const auto hi =
      std::upper_bound(t.begin(), t.end(), x, [](double v, const Node& n) { return v < n.x; });
  const auto lo = std::prev(hi);
  const double w = (x - lo->x) / (hi->x - lo->x);
  return lo->y + w * (hi->y - lo->y);
}

void Require(bool ok, const char* field, double v, const char* what) {
  if (!ok) throw InvalidArgument(field, FormatG(v), what);
}

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<std::pair<double, double>, 8> kGauss{
    {{-0.9602898564975363, 0.1012285362903763},
     {-0.7966664774136267, 0.2223810344533745},
     {-0.5255324099163290, 0.3137066458778873},
     {-0.1834346424956498, 0.3626837833783620},
     {0.1834346424956498, 0.3626837833783620},
     {0.5255324099163290, 0.3137066458778873},
     {0.7966664774136267, 0.2223810344533745},
     {0.9602898564975363, 0.1012285362903763}}};

}  // namespace

double CrossflowLengthFactor(double fineness, bool* extrapolated) {
  Require(std::isfinite(fineness) && fineness > 0.0, "fineness", fineness,
          "must be finite and > 0");
  if (extrapolated != nullptr && (fineness < kEta.front().x || fineness > kEta.back().x))
    *extrapolated = true;
  return Lookup(kEta, fineness);
}

double CrossflowDragCoefficient(double mc, double re_c, bool* extrapolated) {
  Require(std::isfinite(mc) && mc >= 0.0, "crossflow_mach", mc, "must be finite and >= 0");
  Require(std::isfinite(re_c) && re_c >= 0.0, "crossflow_reynolds", re_c,
          "must be finite and >= 0");
  if (extrapolated != nullptr && mc > kMachTableEnd) *extrapolated = true;
  const double cd_mach = Lookup(kCdcMach, mc);
  // Below the drag crisis the factor is 1; at M_c = 0 it lowers C_dc by the crisis of the
  // incompressible cylinder. Compressibility removes the crisis (the separation is then fixed by
  // the shock-induced pressure rise, not by the layer's transition), so the factor fades with M_c.
  const double f_re = re_c > 0.0 ? Lookup(kCdReynolds, std::log10(re_c)) / kSubcriticalCd : 1.0;
  const double w =
      std::clamp((kReynoldsFadeEnd - mc) / (kReynoldsFadeEnd - kReynoldsFadeStart), 0.0, 1.0);
  return cd_mach * (1.0 - w + w * f_re);
}

std::string ViscousCrossflow::Summary() const {
  return "viscous crossflow (Jorgensen): C_N " + FormatG(load.force.z(), 4) + ", C_Y " +
         FormatG(load.force.y(), 4) + "; eta " + FormatG(eta, 3) + " (l/d " + FormatG(fineness, 3) +
         "), C_dc " + FormatG(cdc, 3) + " (M_c " + FormatG(crossflow_mach, 3) + ", Re_c " +
         FormatG(crossflow_reynolds, 3) + "), A_p " + FormatG(planform_area, 4) + " m^2 at x " +
         FormatG(planform_centroid, 4) + " m" + (extrapolated ? ", extrapolated" : "");
}

ViscousCrossflow ComputeViscousCrossflow(const aero::BodyProfile& body,
                                         const aero::Attitude& attitude, double mach,
                                         double reynolds_per_metre,
                                         const aero::ReferenceValues& reference) {
  constexpr double half_pi = 0.5 * std::numbers::pi;
  Require(std::isfinite(attitude.alpha) && std::abs(attitude.alpha) < half_pi, "attitude.alpha",
          attitude.alpha, "must be finite, |alpha| < pi/2 [rad]");
  Require(std::isfinite(attitude.beta) && std::abs(attitude.beta) < half_pi, "attitude.beta",
          attitude.beta, "must be finite, |beta| < pi/2 [rad]");
  Require(std::isfinite(mach) && mach >= 0.0, "mach", mach, "must be finite and >= 0");
  Require(std::isfinite(reynolds_per_metre) && reynolds_per_metre >= 0.0, "reynolds_per_metre",
          reynolds_per_metre, "must be finite and >= 0 [1/m]");
  Require(std::isfinite(reference.area) && reference.area > 0.0, "reference.area", reference.area,
          "must be finite and > 0 [m^2]");
  Require(std::isfinite(reference.length) && reference.length > 0.0, "reference.length",
          reference.length, "must be finite and > 0 [m]");

  ViscousCrossflow out;
  // A_p and its first moment, 8 sub-intervals of 8 Gauss points per profile segment: the
  // segments are smooth inside, so this converges fast (exact for cones and cylinders).
  double ap = 0.0, ap_x = 0.0;
  for (const aero::ProfileSegment& seg : body.segments()) {
    constexpr int kSub = 8;
    const double h = (seg.x_end - seg.x_begin) / kSub;
    for (int s = 0; s < kSub; ++s) {
      const double mid = seg.x_begin + (s + 0.5) * h;
      for (const auto& [t, w] : kGauss) {
        const double x = mid + 0.5 * h * t;
        const double dA = 2.0 * body.Radius(x) * 0.5 * h * w;
        ap += dA;
        ap_x += dA * x;
      }
    }
  }
  const double d = 2.0 * body.max_radius();
  out.planform_area = ap;
  out.planform_centroid = ap > 0.0 ? ap_x / ap : 0.0;
  out.fineness = body.length() / d;
  out.eta = CrossflowLengthFactor(out.fineness, &out.extrapolated);

  // The crossflow is the body-axis y-z part of the wind (aero/forces.hpp): |v_c| = sin(sigma).
  const Eigen::Vector3d vhat = aero::FreestreamDirection(attitude);
  const Eigen::Vector3d vc(0.0, vhat.y(), vhat.z());
  const double sin_sigma = vc.norm();
  out.crossflow_mach = mach * sin_sigma;
  out.crossflow_reynolds = reynolds_per_metre * d * sin_sigma;
  out.cdc = CrossflowDragCoefficient(out.crossflow_mach, out.crossflow_reynolds, &out.extrapolated);

  // Jorgensen's viscous term: magnitude eta C_dc (A_p/A_ref) sin^2(sigma), along v_c / |v_c|.
  const Eigen::Vector3d f = out.eta * out.cdc * (ap / reference.area) * sin_sigma * vc;
  out.load.force = f;
  const Eigen::Vector3d arm =
      Eigen::Vector3d(out.planform_centroid, 0.0, 0.0) - reference.moment_point;
  out.load.moment = arm.cross(f) / reference.length;
  return out;
}

}  // namespace couple
