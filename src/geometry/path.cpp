#include "crossplan/geometry/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/geometry/spline.hpp"

namespace crossplan::geometry {
namespace {

using core::Vec2;

constexpr double kDuplicateTolerance_m = 1e-6;
// Long polyline segments are straight road; a natural spline over one would bulge by metres next
// to a curve, so they get extra knots (a few metres apart) that pin the spline to the chord.
constexpr double kLongSegment_m = 8.0;
constexpr double kDensifiedSpacing_m = 4.0;
constexpr double kTargetStep_m = 0.5;  // arc-length sample grid
constexpr int kBlockSize = 16;         // samples per projection block
constexpr double kCurvatureWindow_m = 3.0;

// 5-point Gauss-Legendre nodes/weights on [-1, 1].
constexpr std::array<double, 5> kGaussNode = {0.0, -0.5384693101056831, 0.5384693101056831,
                                              -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeight = {0.5688888888888889, 0.4786286704993665,
                                                0.4786286704993665, 0.2369268850561891,
                                                0.2369268850561891};

struct Curve {
  CubicSpline x;
  CubicSpline y;
  Vec2 d1(double t) const { return {x.derivative(t), y.derivative(t)}; }
  Vec2 d2(double t) const { return {x.second_derivative(t), y.second_derivative(t)}; }
  Vec2 at(double t) const { return {x.value(t), y.value(t)}; }
  // Arc length from t0 to t1 (same spline interval, so the integrand is smooth).
  double arc(double t0, double t1) const {
    const double mid = 0.5 * (t0 + t1);
    const double half = 0.5 * (t1 - t0);
    double sum = 0.0;
    for (size_t k = 0; k < kGaussNode.size(); ++k) {
      sum += kGaussWeight[k] * d1(mid + half * kGaussNode[k]).norm();
    }
    return sum * half;
  }
};

std::vector<Vec2> drop_duplicates(const std::vector<Vec2>& polyline) {
  std::vector<Vec2> out;
  out.reserve(polyline.size());
  for (const Vec2& point : polyline) {
    if (!point.allFinite()) {
      throw core::Error("Path: polyline point is not finite");
    }
    if (out.empty() || (point - out.back()).norm() > kDuplicateTolerance_m) {
      out.push_back(point);
    }
  }
  return out;
}

// Also returns, for each input vertex, its index among the output points.
std::vector<Vec2> densify(const std::vector<Vec2>& polyline, std::vector<size_t>& vertex_knot) {
  std::vector<Vec2> out;
  vertex_knot.assign(polyline.size(), 0);
  out.push_back(polyline.front());
  for (size_t i = 1; i < polyline.size(); ++i) {
    const Vec2& a = polyline[i - 1];
    const Vec2& b = polyline[i];
    const double length = (b - a).norm();
    if (length > kLongSegment_m) {
      const int pieces = static_cast<int>(std::ceil(length / kDensifiedSpacing_m));
      for (int k = 1; k < pieces; ++k) {
        out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
      }
    }
    vertex_knot[i] = out.size();
    out.push_back(b);
  }
  return out;
}

double point_segment_distance_sq(const Vec2& q, const Vec2& a, const Vec2& b, double& fraction) {
  const Vec2 ab = b - a;
  const double len_sq = ab.squaredNorm();
  fraction = len_sq > 0.0 ? std::clamp((q - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return (a + fraction * ab - q).squaredNorm();
}

}  // namespace

bool is_degenerate(const std::vector<Vec2>& polyline) {
  return drop_duplicates(polyline).size() < 2;
}

Path::Path(const std::vector<Vec2>& polyline) : polyline_(drop_duplicates(polyline)) {
  if (polyline_.size() < 2) {
    throw core::Error("Path: polyline needs >= 2 distinct points (got " +
                      std::to_string(polyline_.size()) + ")");
  }
  std::vector<size_t> vertex_knot;
  const std::vector<Vec2> knots_xy = densify(polyline_, vertex_knot);
  std::vector<double> t(knots_xy.size(), 0.0);
  std::vector<double> xs(knots_xy.size());
  std::vector<double> ys(knots_xy.size());
  for (size_t i = 0; i < knots_xy.size(); ++i) {
    if (i > 0) {
      t[i] = t[i - 1] + (knots_xy[i] - knots_xy[i - 1]).norm();
    }
    xs[i] = knots_xy[i].x();
    ys[i] = knots_xy[i].y();
  }
  const Curve curve{CubicSpline(t, xs), CubicSpline(t, ys)};

  // Cumulative arc length at the knots.
  std::vector<double> s(t.size(), 0.0);
  for (size_t i = 1; i < t.size(); ++i) {
    s[i] = s[i - 1] + curve.arc(t[i - 1], t[i]);
  }
  length_ = s.back();
  vertex_p_m_.reserve(vertex_knot.size());
  for (const size_t knot : vertex_knot) {
    vertex_p_m_.push_back(s[knot]);
  }
  const size_t intervals =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(length_ / kTargetStep_m)));
  step_m_ = length_ / static_cast<double>(intervals);
  inv_step_ = 1.0 / step_m_;

  // Re-parametrize by arc length: for each grid value find t with S(t) = p (Newton per interval).
  samples_.resize(intervals + 1);
  size_t knot = 0;
  for (size_t k = 0; k <= intervals; ++k) {
    const double p = k == intervals ? length_ : static_cast<double>(k) * step_m_;
    while (knot + 2 < t.size() && s[knot + 1] < p) {
      ++knot;
    }
    const double t0 = t[knot];
    const double t1 = t[knot + 1];
    const double target = p - s[knot];
    double tk = t0 + (t1 - t0) * std::clamp(target / (s[knot + 1] - s[knot]), 0.0, 1.0);
    for (int iteration = 0; iteration < 8; ++iteration) {
      const double residual = curve.arc(t0, tk) - target;
      const double speed = curve.d1(tk).norm();
      const double next = std::clamp(tk - residual / speed, t0, t1);
      const double change = std::abs(next - tk);
      tk = next;
      if (change < 1e-12) {
        break;
      }
    }
    const Vec2 d1 = curve.d1(tk);
    const Vec2 d2 = curve.d2(tk);
    const double speed = d1.norm();
    Sample& sample = samples_[k];
    sample.point = curve.at(tk);
    sample.tangent = d1 / speed;
    sample.curvature = core::cross(d1, d2) / (speed * speed * speed);
  }

  // κ as the heading change over ±kCurvatureWindow_m: SUMO shapes wobble by centimetres (lane
  // ends shortened at junction borders, polygonal rings), and an interpolating spline turns that
  // into a noisy second derivative; the heading (first derivative) is smooth, so difference it.
  std::vector<double> unwrapped(samples_.size(), 0.0);
  unwrapped[0] = core::heading_of(samples_[0].tangent);
  for (size_t k = 1; k < samples_.size(); ++k) {
    const double turn = std::atan2(core::cross(samples_[k - 1].tangent, samples_[k].tangent),
                                   samples_[k - 1].tangent.dot(samples_[k].tangent));
    unwrapped[k] = unwrapped[k - 1] + turn;
  }
  const auto half = static_cast<size_t>(std::max(1.0, std::round(kCurvatureWindow_m / step_m_)));
  const size_t last = samples_.size() - 1;
  for (size_t k = 0; k <= last; ++k) {
    const size_t lo = k > half ? k - half : 0;
    const size_t hi = std::min(last, k + half);
    samples_[k].curvature =
        (unwrapped[hi] - unwrapped[lo]) / (static_cast<double>(hi - lo) * step_m_);
  }

  // Bounding circles of the projection blocks (each block's chords lie inside its circle).
  const size_t segments = samples_.size() - 1;
  for (size_t begin = 0; begin < segments; begin += kBlockSize) {
    const size_t end = std::min(segments, begin + kBlockSize);
    Vec2 lo = samples_[begin].point;
    Vec2 hi = lo;
    for (size_t i = begin; i <= end; ++i) {
      lo = lo.cwiseMin(samples_[i].point);
      hi = hi.cwiseMax(samples_[i].point);
    }
    const Vec2 centre = 0.5 * (lo + hi);
    double radius = 0.0;
    for (size_t i = begin; i <= end; ++i) {
      radius = std::max(radius, (samples_[i].point - centre).norm());
    }
    block_centre_.push_back(centre);
    block_radius_.push_back(radius);
  }
}

void Path::locate(double p, size_t& index, double& fraction) const {
  const double u = std::clamp(p, 0.0, length_) * inv_step_;
  const size_t last = samples_.size() - 2;
  index = std::min(static_cast<size_t>(u), last);
  fraction = std::clamp(u - static_cast<double>(index), 0.0, 1.0);
}

Vec2 Path::position(double p) const {
  size_t i = 0;
  double f = 0.0;
  locate(p, i, f);
  // Cubic Hermite between samples with their exact tangents (dφ/dp = ψ, |ψ| = 1).
  const Sample& a = samples_[i];
  const Sample& b = samples_[i + 1];
  const double f2 = f * f;
  const double f3 = f2 * f;
  const double h00 = 2.0 * f3 - 3.0 * f2 + 1.0;
  const double h10 = f3 - 2.0 * f2 + f;
  const double h01 = -2.0 * f3 + 3.0 * f2;
  const double h11 = f3 - f2;
  return h00 * a.point + (h10 * step_m_) * a.tangent + h01 * b.point + (h11 * step_m_) * b.tangent;
}

Vec2 Path::heading(double p) const {
  size_t i = 0;
  double f = 0.0;
  locate(p, i, f);
  // Normalized derivative of the Hermite segment, so heading and position agree.
  const Sample& a = samples_[i];
  const Sample& b = samples_[i + 1];
  const double f2 = f * f;
  const double d00 = 6.0 * f2 - 6.0 * f;
  const double d10 = 3.0 * f2 - 4.0 * f + 1.0;
  const double d11 = 3.0 * f2 - 2.0 * f;
  const Vec2 derivative =
      (d00 * inv_step_) * (a.point - b.point) + d10 * a.tangent + d11 * b.tangent;
  return derivative / derivative.norm();
}

double Path::heading_rad(double p) const {
  return core::heading_of(heading(p));
}

double Path::curvature(double p) const {
  size_t i = 0;
  double f = 0.0;
  locate(p, i, f);
  return (1.0 - f) * samples_[i].curvature + f * samples_[i + 1].curvature;
}

Projection Path::project(const Vec2& xy) const {
  // Coarse: the closest chord between consecutive samples, visiting blocks of samples whose
  // bounding circle could still beat the best so far (exact lower bound, so globally correct).
  const size_t segments = samples_.size() - 1;
  const size_t blocks = (segments + kBlockSize - 1) / kBlockSize;
  double best_sq = std::numeric_limits<double>::infinity();
  size_t best_segment = 0;
  double best_fraction = 0.0;
  auto scan_block = [&](size_t block) {
    const size_t begin = block * kBlockSize;
    const size_t end = std::min(segments, begin + kBlockSize);
    for (size_t i = begin; i < end; ++i) {
      double fraction = 0.0;
      const double d_sq =
          point_segment_distance_sq(xy, samples_[i].point, samples_[i + 1].point, fraction);
      if (d_sq < best_sq) {
        best_sq = d_sq;
        best_segment = i;
        best_fraction = fraction;
      }
    }
  };
  // Lower bounds per block; start with the most promising one.
  thread_local std::vector<double> lower;
  lower.resize(blocks);
  size_t first = 0;
  for (size_t block = 0; block < blocks; ++block) {
    const double gap = (xy - block_centre_[block]).norm() - block_radius_[block];
    lower[block] = gap > 0.0 ? gap * gap : 0.0;
    if (lower[block] < lower[first]) {
      first = block;
    }
  }
  scan_block(first);
  for (size_t block = 0; block < blocks; ++block) {
    if (block != first && lower[block] <= best_sq) {
      scan_block(block);
    }
  }

  // Fine: Newton on g(p) = (φ(p) - xy)·ψ(p) = 0 near the best chord, g' = 1 + κ (φ - xy)·n.
  double p = (static_cast<double>(best_segment) + best_fraction) * step_m_;
  const double lo = std::max(0.0, p - step_m_);
  const double hi = std::min(length_, p + step_m_);
  for (int iteration = 0; iteration < 6; ++iteration) {
    const Vec2 offset = position(p) - xy;
    const Vec2 tangent = heading(p);
    const Vec2 normal(-tangent.y(), tangent.x());
    const double g = offset.dot(tangent);
    // The local (unsmoothed) curvature of the sample segment: the smoothed κ would slow Newton.
    size_t i = 0;
    double f = 0.0;
    locate(p, i, f);
    const Vec2& ta = samples_[i].tangent;
    const Vec2& tb = samples_[i + 1].tangent;
    const double local_curvature = std::atan2(core::cross(ta, tb), ta.dot(tb)) * inv_step_;
    const double slope = 1.0 + local_curvature * offset.dot(normal);
    if (slope < 0.1) {
      break;  // near the centre of curvature: keep the chord estimate
    }
    const double next = std::clamp(p - g / slope, lo, hi);
    const double change = std::abs(next - p);
    p = next;
    if (change < 1e-9) {
      break;
    }
  }
  Projection result;
  result.p_m = p;
  result.point = position(p);
  result.distance_m = (result.point - xy).norm();
  return result;
}

}  // namespace crossplan::geometry
