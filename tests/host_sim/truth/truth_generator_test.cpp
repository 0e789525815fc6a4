// The truth generator on motions with closed-form answers, and its self-consistency: the rates
// and the specific force it reports are what its own trajectory actually does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "hins/sim/truth/geodetic.hpp"
#include "hins/sim/truth/normal_gravity.hpp"
#include "hins/sim/truth/wgs84.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::sim {
namespace {

using truth::kEarthRate_radps;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

TrajectorySpec spec_at_48_5(std::vector<MotionSegment> segments, double duration_s) {
  TrajectorySpec spec;
  spec.start.lat_deg = 48.5;
  spec.start.lon_deg = 35.0;
  spec.start.h_m = 500.0;
  spec.segments = std::move(segments);
  spec.duration_s = duration_s;
  return spec;
}

double wrap_rad(double a) { return std::remainder(a, kTwoPi); }

// Meridian radius M and prime-vertical radius N, written here only to state the expected answers.
double meridian_radius(double lat) {
  const double w2 = 1.0 - truth::kEccentricitySq * std::sin(lat) * std::sin(lat);
  return truth::kSemiMajor_m * (1.0 - truth::kEccentricitySq) / (w2 * std::sqrt(w2));
}
double normal_radius(double lat) {
  return truth::kSemiMajor_m / std::sqrt(1.0 - truth::kEccentricitySq * std::sin(lat) * std::sin(lat));
}
// Arc length along the meridian at height h (Simpson, 2000 panels: exact to ~1e-10 m here).
double meridian_arc_m(double lat0, double lat1, double h) {
  const int n = 2000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * (meridian_radius(lat0 + (lat1 - lat0) * i / n) + h);
  }
  return sum * (lat1 - lat0) / (3.0 * n);
}

Eigen::Matrix3d c_eb(const TruthPoint& p) {
  return truth::ned_to_ecef(truth::make_geodetic(p.lat_rad, p.lon_rad, p.h_m)) * p.q_nb.toRotationMatrix();
}

template <class F>
auto central_difference(F&& f, double t, double step) {
  const double c[4] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  decltype(f(t)) d = c[0] * (f(t + step) - f(t - step));
  for (int k = 2; k <= 4; ++k) d += c[k - 1] * (f(t + k * step) - f(t - k * step));
  return decltype(f(t))(d / step);
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

TEST(TruthAtRest, SpecificForceIsGravityUpAndRateIsEarthRateInBody) {
  TrajectorySpec spec = spec_at_48_5({{.name = "rest", .duration_s = 1.0}}, 1.0);
  spec.start.roll_deg = 10;
  spec.start.pitch_deg = 5;
  spec.start.yaw_deg = 30;
  TruthGenerator gen(spec);
  const double lat = 48.5 * kDeg;
  const double gamma = 9.807816187962768;  // geometry.json's formula at 48.5 N, 500 m
  const Eigen::Matrix3d c_bn = gen.initial().q_nb.toRotationMatrix().transpose();
  const Eigen::Vector3d f_b = c_bn * Eigen::Vector3d(0, 0, -gamma);
  const Eigen::Vector3d omega_b = c_bn * Eigen::Vector3d(std::cos(lat), 0, -std::sin(lat)) * kEarthRate_radps;
  const Eigen::Vector3d r0 = gen.initial().r_e_m;
  while (!gen.done()) {
    const TruthInterval& iv = gen.next_interval();
    EXPECT_NEAR((iv.end.f_b_mps2 - f_b).norm(), 0.0, 1e-13);
    EXPECT_NEAR((iv.end.omega_ib_b_radps - omega_b).norm(), 0.0, 1e-18);
    EXPECT_NEAR(iv.end.domega_ib_b_radps2.norm(), 0.0, 1e-20);
    EXPECT_NEAR((interval_average(iv, [](const TruthPoint& p) { return p.f_b_mps2; }) - f_b).norm(), 0.0, 1e-13);
    EXPECT_NEAR((iv.end.r_e_m - r0).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR(gen.initial().roll_rad, 10 * kDeg, 1e-15);
  EXPECT_NEAR(gen.initial().h_m, 500.0, 1e-8);
}

class ConstantBodyXAcceleration : public testing::TestWithParam<double> {};

// 20 s at 20 m/s^2 from rest, level, heading north (0) or east (90 deg): v = a t, the distance
// along the meridian or the parallel is a t^2 / 2, and the specific force carries exactly the
// Coriolis and curvature terms of a level path on the ellipsoid.
TEST_P(ConstantBodyXAcceleration, FollowsHalfATSquaredAlongTheEllipsoid) {
  const double heading = GetParam() * kDeg, a = 20.0;
  TrajectorySpec spec = spec_at_48_5({{.name = "boost", .duration_s = 20.0, .accel_body_mps2 = {a, 0, 0}}}, 20.0);
  spec.start.yaw_deg = GetParam();
  TruthGenerator gen(spec);
  const TruthPoint p0 = gen.initial();
  double max_dist_err = 0, max_f_err = 0;
  while (!gen.done()) {
    const TruthPoint& p = gen.next_interval().end;
    const double t = p.t_s, v = a * t;
    EXPECT_NEAR((p.v_ned_mps - v * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0)).norm(), 0.0, 1e-11);
    EXPECT_NEAR(p.h_m, 500.0, 1e-8);
    const double dist = GetParam() == 0 ? meridian_arc_m(p0.lat_rad, p.lat_rad, 500.0)
                                        : (p.lon_rad - p0.lon_rad) * (normal_radius(p.lat_rad) + 500.0) *
                                              std::cos(p.lat_rad);
    max_dist_err = std::max(max_dist_err, std::abs(dist - 0.5 * a * t * t));
    const double s = std::sin(p.lat_rad), c = std::cos(p.lat_rad);
    const double gamma = truth::normal_gravity_mps2(s, p.h_m);
    Eigen::Vector3d f_b_expected;
    if (GetParam() == 0) {
      f_b_expected = {a, -2 * kEarthRate_radps * s * v, v * v / (meridian_radius(p.lat_rad) + 500.0) - gamma};
    } else {
      const double lon_rate = v / ((normal_radius(p.lat_rad) + 500.0) * c);
      EXPECT_NEAR(p.lat_rad, p0.lat_rad, 1e-15);  // a constant NED velocity east stays on the parallel
      f_b_expected = {a, -(2 * kEarthRate_radps + lon_rate) * s * v, (2 * kEarthRate_radps + lon_rate) * c * v - gamma};
    }
    max_f_err = std::max(max_f_err, (p.f_b_mps2 - f_b_expected).norm());
  }
  EXPECT_LT(max_dist_err, 1e-6);
  EXPECT_LT(max_f_err, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(HeadingNorthAndEast, ConstantBodyXAcceleration, testing::Values(0.0, 90.0));

TEST(TruthSpinning, ConstantRateGrowsRollLinearlyAndAveragesMatchClosedForm) {
  const double spin = kTwoPi;  // 360 deg/s
  TrajectorySpec spec = spec_at_48_5({{.name = "spin", .duration_s = 2.0}}, 2.0);
  spec.start.euler_rate_dps = {360, 0, 0};
  TruthGenerator gen(spec);
  const double lat = 48.5 * kDeg, gamma = 9.807816187962768, dt = spec.cycle_s;
  double max_avg_err = 0;
  while (!gen.done()) {
    const TruthInterval& iv = gen.next_interval();
    const TruthPoint& p = iv.end;
    const double t = p.t_s, t0 = iv.t_begin_s;
    EXPECT_NEAR(wrap_rad(p.roll_rad - spin * t), 0.0, 1e-12);
    EXPECT_NEAR(p.omega_ib_b_radps.x(), spin + kEarthRate_radps * std::cos(lat), 1e-15);
    EXPECT_NEAR(std::hypot(p.omega_ib_b_radps.y(), p.omega_ib_b_radps.z()), kEarthRate_radps * std::sin(lat), 1e-18);
    const Eigen::Vector3d domega = -Eigen::Vector3d(spin, 0, 0).cross(p.omega_ib_b_radps);
    EXPECT_NEAR((p.domega_ib_b_radps2 - domega).norm(), 0.0, 1e-17);
    EXPECT_NEAR((p.f_b_mps2 - gamma * Eigen::Vector3d(0, -std::sin(spin * t), -std::cos(spin * t))).norm(), 0, 1e-12);
    // Closed-form means of -gamma sin(w t) and -gamma cos(w t) over (t - dt, t].
    const Eigen::Vector3d f_avg = interval_average(iv, [](const TruthPoint& q) { return q.f_b_mps2; });
    const Eigen::Vector3d f_avg_expected(0, gamma * (std::cos(spin * t) - std::cos(spin * t0)) / (spin * dt),
                                         -gamma * (std::sin(spin * t) - std::sin(spin * t0)) / (spin * dt));
    max_avg_err = std::max(max_avg_err, (f_avg - f_avg_expected).norm());
    EXPECT_NEAR(interval_average(iv, [](const TruthPoint& q) { return q.t_s; }), t - 0.5 * dt, 1e-15);
  }
  EXPECT_LT(max_avg_err, 1e-12);
}

TEST(TruthSpinning, ConstantRollAccelerationGivesQuadraticRollAndRatesStayContinuous) {
  const double alpha = 36 * kDeg;
  TrajectorySpec spec = spec_at_48_5({{.name = "spin-up", .duration_s = 10.0, .euler_accel_dps2 = {36, 0, 0}},
                                      {.name = "spin", .duration_s = 5.0},
                                      {.name = "set", .duration_s = 1.0, .euler_rate_dps = Eigen::Vector3d(-90, 0, 0)}},
                                     16.0);
  TruthGenerator gen(spec);
  const double lat = 48.5 * kDeg, dt = spec.cycle_s;
  while (!gen.done()) {
    const TruthInterval& iv = gen.next_interval();
    const double t = iv.t_end_s;
    double roll, rate, accel;
    if (t <= 10.0 + 1e-9) {
      roll = 0.5 * alpha * t * t, rate = alpha * t, accel = alpha;
      // The mean of a linear rate is its mid-interval value.
      EXPECT_NEAR(interval_average(iv, [](const TruthPoint& q) { return q.omega_ib_b_radps.x(); }),
                  alpha * (t - 0.5 * dt) + kEarthRate_radps * std::cos(lat), 1e-13);
    } else if (t <= 15.0 + 1e-9) {
      roll = 50 * alpha + 10 * alpha * (t - 10), rate = 10 * alpha, accel = 0;
    } else {
      roll = 50 * alpha + 50 * alpha - 90 * kDeg * (t - 15), rate = -90 * kDeg, accel = 0;
    }
    EXPECT_NEAR(wrap_rad(iv.end.roll_rad - roll), 0.0, 1e-12) << t;
    EXPECT_NEAR(iv.end.omega_ib_b_radps.x(), rate + kEarthRate_radps * std::cos(lat), 1e-14) << t;
    EXPECT_NEAR(iv.end.domega_ib_b_radps2.x(), accel, 1e-15) << t;
  }
}

TEST(TruthHoldHeight, DropsTheVerticalPartOfAPitchedThrust) {
  TrajectorySpec spec = spec_at_48_5(
      {{.name = "pitched boost", .duration_s = 20.0, .accel_body_mps2 = {20, 0, 0}, .hold_height = true}}, 20.0);
  spec.start.pitch_deg = 10;
  TruthGenerator gen(spec);
  while (!gen.done()) {
    const TruthPoint& p = gen.next_interval().end;
    EXPECT_NEAR(p.h_m, 500.0, 1e-8);
    EXPECT_EQ(p.v_ned_mps.z(), 0.0);
    EXPECT_NEAR(p.v_ned_mps.x(), 20 * std::cos(10 * kDeg) * p.t_s, 1e-10);
  }
}

// A level cruise north at 400 m/s, spinning at 360 deg/s, then 10 s of 3 m/s^2 east in NED (the
// lift tilted sideways, which body-axis accelerations cannot give on a spinning body) and back
// to straight flight. The NED velocity changes by exactly a T, the height holds, and the
// specific force is f_n = a_n + (2 w_ie + w_en) x v_n - g_n throughout (closed form).
TEST(TruthNedAcceleration, TiltsTheLiftOfASpinningCruiseAndChangesTheVelocityByAT) {
  const double a_e = 3.0, t_man = 10.0;
  TrajectorySpec spec = spec_at_48_5({{.name = "cruise", .duration_s = 5.0, .hold_height = true},
                                      {.name = "tilted", .duration_s = t_man, .accel_ned_mps2 = {0, a_e, 0},
                                       .hold_height = true},
                                      {.name = "straight", .duration_s = 5.0, .hold_height = true}},
                                     20.0);
  spec.start.v_ned_mps = {400, 0, 0};
  spec.start.euler_rate_dps = {360, 0, 0};
  TruthGenerator gen(spec);
  double max_f_err = 0, max_tilt_deg = 0, max_v_err = 0;
  while (!gen.done()) {
    const TruthPoint& p = gen.next_interval().end;
    const double t = p.t_s;
    const double in_man = std::clamp(t - 5.0, 0.0, t_man);
    max_v_err = std::max(max_v_err, (p.v_ned_mps - Eigen::Vector3d(400, a_e * in_man, 0)).norm());
    EXPECT_NEAR(p.h_m, 500.0, 1e-7) << t;
    const truth::Geodetic g = truth::make_geodetic(p.lat_rad, p.lon_rad, p.h_m);
    const Eigen::Vector3d v = p.v_ned_mps;
    const double rn = normal_radius(p.lat_rad) + p.h_m, rm = meridian_radius(p.lat_rad) + p.h_m;
    const Eigen::Vector3d omega_en(v.y() / rn, -v.x() / rm, -v.y() * std::tan(p.lat_rad) / rn);
    const Eigen::Vector3d omega_ie = kEarthRate_radps * Eigen::Vector3d(std::cos(p.lat_rad), 0, -std::sin(p.lat_rad));
    const Eigen::Vector3d a_n = (t > 5.0 && t <= 5.0 + t_man) ? Eigen::Vector3d(0, a_e, 0) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d g_n = truth::ned_to_ecef(g).transpose() * truth::normal_gravity_e_mps2(g);
    const Eigen::Vector3d f_n = a_n + (2 * omega_ie + omega_en).cross(v) - g_n;
    max_f_err = std::max(max_f_err, (p.q_nb * p.f_b_mps2 - f_n).norm());
    const double tilt_deg = std::atan2(f_n.y(), -f_n.z()) / kDeg;
    if (t > 5.0 && t <= 5.0 + t_man) {
      // East of the vertical by atan(a / g), less the Coriolis tilt west (2 W sin L V / g, 0.26 deg).
      EXPECT_NEAR(tilt_deg, std::atan(a_e / g_n.z()) / kDeg, 0.3) << t;
      max_tilt_deg = std::max(max_tilt_deg, tilt_deg);
    }
  }
  EXPECT_LT(max_v_err, 1e-10);
  EXPECT_LT(max_f_err, 1e-9);
  EXPECT_GT(max_tilt_deg, 16.5);
  std::printf("NED acceleration: velocity %.3g m/s, specific force %.3g m/s^2, lift tilt %.3f deg\n", max_v_err,
              max_f_err, max_tilt_deg);
}

// A motion with every kind of term: tumbling attitude, rotating lateral thrust, climb, heading.
TrajectorySpec tumbling_spec() {
  TrajectorySpec spec = spec_at_48_5(
      {{.name = "tumble", .duration_s = 1.0, .accel_body_mps2 = {15, 4, -3}, .euler_accel_dps2 = {36, -5, 8}}}, 1.0);
  spec.start.v_ned_mps = {250, 120, -30};
  spec.start.euler_rate_dps = {360, 20, -15};
  spec.start.roll_deg = 10;
  spec.start.pitch_deg = 20;
  spec.start.yaw_deg = 40;
  return spec;
}

TEST(TruthSelfConsistency, RatesAreTheTurnOfCebAndSpecificForceIsTheAccelerationOfTheTrajectory) {
  TruthGenerator gen(tumbling_spec());
  const Eigen::Vector3d omega_ie_e(0, 0, kEarthRate_radps);
  double max_rate_err = 0, max_domega_err = 0, max_f_err = 0;
  for (int n = 0; n < 60; ++n) {
    const TruthInterval& iv = gen.next_interval();
    const double t = 0.5 * (iv.t_begin_s + iv.t_end_s), step = 1e-3;
    const TruthPoint p = gen.at(t);
    const Eigen::Matrix3d c = c_eb(p);
    const Eigen::Matrix3d c_dot = central_difference([&](double s) { return c_eb(gen.at(s)); }, t, step);
    const Eigen::Vector3d omega_ib = vee(c.transpose() * c_dot) + c.transpose() * omega_ie_e;
    max_rate_err = std::max(max_rate_err, (omega_ib - p.omega_ib_b_radps).norm());
    const Eigen::Vector3d domega =
        central_difference([&](double s) { return gen.at(s).omega_ib_b_radps; }, t, step);
    max_domega_err = std::max(max_domega_err, (domega - p.domega_ib_b_radps2).norm());
    // Newton in ECEF: dv_e/dt = C_eb f_b - 2 w_ie x v_e + g_e.
    const Eigen::Vector3d a_e = central_difference([&](double s) { return gen.at(s).v_e_mps; }, t, step);
    const Eigen::Vector3d a_expected = c * p.f_b_mps2 - 2 * omega_ie_e.cross(p.v_e_mps) +
                                       truth::normal_gravity_e_mps2(truth::make_geodetic(p.lat_rad, p.lon_rad, p.h_m));
    max_f_err = std::max(max_f_err, (a_e - a_expected).norm());
  }
  EXPECT_LT(max_rate_err, 1e-12);
  EXPECT_LT(max_domega_err, 1e-11);
  EXPECT_LT(max_f_err, 1e-9);  // limited by the derivative of the cubic dense output
  std::printf("self-consistency: rate %.3g rad/s, domega %.3g rad/s^2, accel %.3g m/s^2\n", max_rate_err,
              max_domega_err, max_f_err);
}

TEST(TruthDenseOutput, AgreesWithTheIntervalNodesAndEndAndRefusesOtherTimes) {
  TruthGenerator gen(tumbling_spec());
  EXPECT_EQ(gen.at(0.0).r_e_m, gen.initial().r_e_m);
  EXPECT_THROW((void)gen.at(0.005), std::out_of_range);
  Eigen::Vector3d last_end_r = gen.initial().r_e_m;
  for (int n = 0; n < 20; ++n) {
    const TruthInterval& iv = gen.next_interval();
    EXPECT_EQ(iv.nodes.size(), 60u);
    double weight_sum = 0;
    for (double w : iv.weights) weight_sum += w;
    EXPECT_NEAR(weight_sum, 1.0, 1e-15);
    EXPECT_GT(iv.nodes.front().t_s, iv.t_begin_s);
    EXPECT_LT(iv.nodes.back().t_s, iv.t_end_s);
    const TruthPoint at_end = gen.at(iv.t_end_s);
    EXPECT_EQ(at_end.r_e_m, iv.end.r_e_m);
    EXPECT_EQ(at_end.f_b_mps2, iv.end.f_b_mps2);
    EXPECT_EQ(gen.at(iv.t_begin_s).r_e_m, last_end_r);
    EXPECT_EQ(gen.at(iv.nodes[17].t_s).omega_ib_b_radps, iv.nodes[17].omega_ib_b_radps);
    EXPECT_THROW((void)gen.at(iv.t_end_s + 1e-3), std::out_of_range);
    EXPECT_THROW((void)gen.at(iv.t_begin_s - 1e-3), std::out_of_range);
    last_end_r = iv.end.r_e_m;
  }
  while (!gen.done()) gen.next_interval();
  EXPECT_THROW(gen.next_interval(), std::logic_error);
}

TEST(TruthDeterminism, SameSpecGivesBitIdenticalOutput) {
  TruthGenerator a(tumbling_spec()), b(tumbling_spec());
  while (!a.done()) {
    const TruthInterval& ia = a.next_interval();
    const TruthInterval& ib = b.next_interval();
    for (std::size_t i = 0; i < ia.nodes.size(); ++i) {
      ASSERT_EQ(std::memcmp(ia.nodes[i].f_b_mps2.data(), ib.nodes[i].f_b_mps2.data(), 3 * sizeof(double)), 0);
      ASSERT_EQ(std::memcmp(ia.nodes[i].omega_ib_b_radps.data(), ib.nodes[i].omega_ib_b_radps.data(), 24), 0);
    }
    ASSERT_EQ(std::memcmp(ia.end.r_e_m.data(), ib.end.r_e_m.data(), 3 * sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(ia.end.v_ned_mps.data(), ib.end.v_ned_mps.data(), 3 * sizeof(double)), 0);
  }
  EXPECT_TRUE(b.done());
}

}  // namespace
}  // namespace hins::sim
