// The distance search's coarse first pass (distance_search.cpp) leaves out only
// points and segments that a bound says cannot win, so its result must equal,
// bit for bit, an exhaustive search over every point and segment with the same
// integer arithmetic, and the chunk search that motions without coarse points
// (a model written out without them, as the microcontroller's generated one)
// still use. Checked on random trajectories anywhere inside the sensor limit,
// with repeated points, single points and every point count up to the
// capacity, at exact hits, at the limits and beyond them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "glovebridge/core/distance_search.hpp"
#include "glovebridge/core/int_math.hpp"
#include "glovebridge/core/model.hpp"
#include "glovebridge/core/motion_mix.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

using core::MixDistance;

namespace {

constexpr std::int32_t kLimit = core::kSensorLimitDeg << 16;
constexpr std::int32_t kStep = 1 << core::kCoarseShift, kHalfStep = kStep / 2;  // in Q16 steps

// Every point and every segment, the formulas of distance_search.cpp written out
// again without any skipping.
std::uint32_t exhaustive(const core::Motion& m, const core::Sensors& s, MixDistance how) {
  const int n = m.point_count;
  if (n == 0) return UINT32_MAX;
  std::int64_t best = INT64_MAX;
  for (int k = 0; k < n; ++k) {
    std::int64_t d2 = 0;
    for (int f = 0; f < core::kFingers; ++f) {
      const std::int64_t w = std::int64_t{s[f].raw} - m.point[k][f].raw;
      d2 += w * w;
    }
    best = std::min(best, d2);
  }
  for (int k = 0; how == MixDistance::polyline && k + 1 < n; ++k) {
    const std::int64_t len = m.segment_length[k];
    if (len == 0) continue;
    std::int64_t w[core::kFingers], e[core::kFingers], dot = 0;
    for (int f = 0; f < core::kFingers; ++f) {
      w[f] = std::int64_t{s[f].raw} - m.point[k][f].raw;
      e[f] = std::int64_t{m.point[k + 1][f].raw} - m.point[k][f].raw;
      dot += w[f] * e[f];
    }
    if (dot <= 0 || dot / len >= len) continue;
    const std::int64_t t = ((dot / len) << 24) / len;
    std::int64_t d2 = 0;
    for (int f = 0; f < core::kFingers; ++f) {
      const std::int64_t r = w[f] - core::round_shift(e[f] * t, 24);
      d2 += r * r;
    }
    best = std::min(best, d2);
  }
  return core::isqrt64(static_cast<std::uint64_t>(best));
}

// The same motion without its coarse points: distance_to_motion then takes the
// chunk search.
// (A build without the coarse pass, GLOVEBRIDGE_COARSE_SEARCH 0, has only the
// chunk search: then both sides are it.)
core::Motion without_coarse(core::Motion m) {
#if GLOVEBRIDGE_COARSE_SEARCH
  m.coarse_count = 0;
#endif
  return m;
}

// Every point inside the sensor limit, as compile() ensures (the generators
// here can step past it).
bool inside_limit(const core::Motion& m) {
  for (int k = 0; k < m.point_count; ++k)
    for (const core::Q16 v : m.point[k])
      if (v.raw > kLimit || v.raw < -kLimit) return false;
  return true;
}

struct Search {
  std::uint32_t coarse, chunks, plain;
};

Search search(const core::Motion& m, const core::Sensors& s, MixDistance how) {
  return {core::distance_to_motion(m, s, how), core::distance_to_motion(without_coarse(m), s, how),
          exhaustive(m, s, how)};
}

// A motion of n points placed directly (prepare_segments fills the rest),
// uniformly inside +-spread degrees around centre, with some points repeated.
core::Motion random_motion(std::mt19937& rng, int n, double centre, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> coin(0, 5);
  core::Motion m;
  m.point_count = static_cast<std::uint8_t>(n);
  for (int k = 0; k < n; ++k) {
    if (k > 0 && coin(rng) == 0) {
      m.point[k] = m.point[k - 1];  // repeated point: a segment of length 0
      continue;
    }
    for (int f = 0; f < core::kFingers; ++f) {
      const double v = std::clamp(centre + spread * u(rng), -512.0, 512.0);
      m.point[k][f] = core::Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536)));
    }
  }
  core::prepare_segments(m);
  return m;
}

core::Sensors random_sensors(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  core::Sensors s{};
  for (auto& v : s)
    v = core::Q16::from_raw(
        static_cast<std::int32_t>(std::lround(std::clamp(u(rng), -512.0, 512.0) * 65536)));
  return s;
}

using Vec = std::array<double, core::kFingers>;

// A random direction, length 1.
Vec unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  Vec v;
  double len2 = 0;
  for (double& x : v) {
    x = g(rng);
    len2 += x * x;
  }
  for (double& x : v) x /= std::sqrt(len2);
  return v;
}

core::Q16 deg(double v) {
  return core::Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536)));
}

#define EXPECT_SAME_SEARCH(m, s, how)                                                   \
  do {                                                                                  \
    const Search r_ = search(m, s, how);                                                \
    ASSERT_EQ(r_.coarse, r_.plain) << "coarse pass, " << (m).point_count << " points";  \
    ASSERT_EQ(r_.chunks, r_.plain) << "chunk search, " << (m).point_count << " points"; \
  } while (0)

}  // namespace

#if GLOVEBRIDGE_COARSE_SEARCH
TEST(CoarseSearch, PrepareFillsTheCoarsePoints) {
  std::mt19937 rng(1);
  const core::Motion m = random_motion(rng, 37, 0, 500);
  EXPECT_EQ(m.coarse_count, 37);
  for (int k = 0; k < 37; ++k) {
    const auto& g = m.coarse[k / 4];
    const int j = 2 * (k % 4);
    const std::int16_t got[core::kFingers] = {g[j], g[j + 1], g[8 + j], g[8 + j + 1], g[16 + j]};
    for (int f = 0; f < core::kFingers; ++f) {
      // Rounded to nearest: within half a coarse step.
      const std::int64_t back = std::int64_t{got[f]} << core::kCoarseShift;
      ASSERT_LE(std::abs(back - m.point[k][f].raw), kHalfStep) << k << " " << f;
    }
    ASSERT_EQ(g[16 + j + 1], 0);  // the pad lane of the (4, 0) pair
  }
  for (int k = 37; k < core::kCoarseLanes; ++k) ASSERT_EQ(m.coarse_reach[k], 0);
  EXPECT_EQ(m.coarse_reach[36], 0);  // no segment after the last point
}
#endif

TEST(CoarseSearch, PointsBeyondTheLimitTurnTheCoarsePassOff) {
  core::Motion m;
  m.point_count = 2;
  m.point[1][3] = core::Q16::from_raw(kLimit + 1);  // only a hand-made model can do this
  core::prepare_segments(m);
#if GLOVEBRIDGE_COARSE_SEARCH
  EXPECT_EQ(m.coarse_count, 0);
#endif
  const core::Sensors s{};
  EXPECT_EQ(core::distance_to_motion(m, s, MixDistance::polyline),
            exhaustive(m, s, MixDistance::polyline));
}

// Random trajectories of every length up to the capacity, inputs near them
// (where candidates crowd) and anywhere in the range.
TEST(CoarseSearch, EqualsTheExhaustiveSearchOnRandomTrajectories) {
  std::mt19937 rng(7);
  std::normal_distribution<double> near(0, 3);
  for (int n = 1; n <= core::kMaxPoints; ++n) {
    for (int rep = 0; rep < 6; ++rep) {
      const double spread = rep % 3 == 0 ? 512 : (rep % 3 == 1 ? 60 : 5);
      const core::Motion m = random_motion(rng, n, rep % 2 ? 0 : 200, spread);
      for (int i = 0; i < 120; ++i) {
        core::Sensors s = random_sensors(rng, -512, 512);
        if (i % 2) {
          const auto& p = m.point[static_cast<std::size_t>(i) % n];
          for (int f = 0; f < core::kFingers; ++f) {
            const double v = std::clamp(core::to_double(p[f]) + near(rng), -512.0, 512.0);
            s[f] = core::Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536)));
          }
        }
        for (const auto how : {MixDistance::polyline, MixDistance::points})
          EXPECT_SAME_SEARCH(m, s, how);
      }
    }
  }
}

// The curved models of the benchmarks and the reference-match tests.
TEST(CoarseSearch, EqualsTheExhaustiveSearchOnCurvedModels) {
  for (const auto& [motions, points, seed] : {std::tuple{3, 32, 2u}, {8, 64, 5u}, {4, 64, 13u}}) {
    const auto res = model::compile(test_models::curved_model(motions, points, seed));
    ASSERT_TRUE(res.ok());
    std::mt19937 rng(seed);
    std::normal_distribution<double> near(0, 3);
    for (int i = 0; i < 4000; ++i) {
      const core::Motion& m = res.model.motion[i % motions];
      core::Sensors s = random_sensors(rng, -40, 300);
      if (i % 2) {
        const auto& p = m.point[static_cast<std::size_t>(i / 2) % points];
        for (int f = 0; f < core::kFingers; ++f)
          s[f] = core::Q16::from_raw(p[f].raw + static_cast<std::int32_t>(near(rng) * 65536));
      }
      for (const auto how : {MixDistance::polyline, MixDistance::points})
        EXPECT_SAME_SEARCH(m, s, how);
    }
  }
}

// S in the middle, the points around it at nearly the same distance: within
// the coarse pass's own uncertainty (2 sqrt(5) coarse steps, 0.28 degrees), so that
// only the exact distances can tell the nearest, and a threshold any tighter
// than the bound leaves it out.
TEST(CoarseSearch, NearTiesBetweenPoints) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const core::Sensors s = random_sensors(rng, -200, 200);
    const double d = 300 * u(rng);
    core::Motion m;
    m.point_count = static_cast<std::uint8_t>(2 + i % (core::kMaxPoints - 1));
    for (int k = 0; k < m.point_count; ++k) {
      const Vec dir = unit(rng);
      const double r = d + 0.6 * u(rng);
      for (int f = 0; f < core::kFingers; ++f)
        m.point[k][f] = deg(core::to_double(s[f]) + r * dir[f]);
    }
    core::prepare_segments(m);
    if (!inside_limit(m)) continue;
    for (const auto how : {MixDistance::points, MixDistance::polyline})
      EXPECT_SAME_SEARCH(m, s, how);
  }
}

// The worst case of the rounding, built on purpose: every coordinate of S just
// below a half coarse step (rounded down), of A and B just above one (rounded up),
// A beyond S in every finger and B short of it. A's coarse distance then comes
// out up to sqrt(5) steps too long and B's up to sqrt(5) too short, so A can
// be the nearest point while coarsely up to 2 sqrt(5) = 4.47 steps farther than
// B: the margin the threshold must keep.
TEST(CoarseSearch, TheRoundingsWorstCaseForPoints) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> j(0, 3), base(-1500, 1500), far(200, 1400);
  int wide = 0;
  for (int i = 0; i < 20000; ++i) {
    core::Sensors s{};
    core::Motion m;
    m.point_count = 2;
    const int ja = far(rng), jb = ja + j(rng) - 1;
    for (int f = 0; f < core::kFingers; ++f) {
      const std::int32_t sf = base(rng) * kStep + kHalfStep - 1;
      s[f] = core::Q16::from_raw(sf);
      m.point[i % 2][f] = core::Q16::from_raw(sf + (ja + j(rng)) * kStep + 2);      // A
      m.point[1 - i % 2][f] = core::Q16::from_raw(sf - (jb + j(rng)) * kStep + 2);  // B
    }
    core::prepare_segments(m);
    if (!inside_limit(m)) continue;
    EXPECT_SAME_SEARCH(m, s, MixDistance::points);
    EXPECT_SAME_SEARCH(m, s, MixDistance::polyline);
    // Count the cases where the truly nearest point is coarsely over 3.5 steps
    // farther than the other: a threshold with less margin would miss them.
    const auto d2 = [&](int k, bool coarse) {
      double sum = 0;
      for (int f = 0; f < core::kFingers; ++f) {
        const std::int32_t a = s[f].raw, b = m.point[k][f].raw;
        const int sh = core::kCoarseShift;
        const double d =
            coarse ? ((a + kHalfStep) >> sh) - ((b + kHalfStep) >> sh) : (a - b) / double{kStep};
        sum += d * d;
      }
      return std::sqrt(sum);
    };
    const int a = i % 2;
    wide += d2(a, false) < d2(1 - a, false) && d2(a, true) - d2(1 - a, true) > 3.5;
  }
  EXPECT_GT(wide, 20);
}

// A segment whose foot is barely inside, next to its first point A, with the
// far end B up to 200 degrees away: the case where |P - F|^2 >= max(w) - |e|^2
// is tight, and the nearest place is the segment by a small margin over A. A
// third point C lies between the two distances, so that it sets the threshold.
TEST(CoarseSearch, SegmentsWhoseFootIsNextToAnEnd) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  int segment_won = 0;
  for (int i = 0; i < 4000; ++i) {
    const core::Sensors s = random_sensors(rng, -100, 100);
    const Vec along = unit(rng), c_dir = unit(rng);
    Vec across = unit(rng);
    double dot = 0, len2 = 0;
    for (int f = 0; f < core::kFingers; ++f) dot += across[f] * along[f];
    for (int f = 0; f < core::kFingers; ++f) {
      across[f] -= dot * along[f];  // perpendicular to the segment
      len2 += across[f] * across[f];
    }
    const double d = 200 * u(rng), proj = 3 * u(rng), len = 5 + 195 * u(rng);
    const double to_a = std::sqrt(d * d + proj * proj);
    const double to_c = d + (to_a - d) * u(rng);
    core::Motion m;
    m.point_count = 3;
    for (int f = 0; f < core::kFingers; ++f) {
      const double p = core::to_double(s[f]), foot = p + d * across[f] / std::sqrt(len2);
      const double pts[3] = {foot - proj * along[f], foot + (len - proj) * along[f],
                             p + to_c * c_dir[f]};
      // Either direction along the polyline: A first or B first.
      for (int k = 0; k < 3; ++k) m.point[i % 2 ? k : (k < 2 ? 1 - k : 2)][f] = deg(pts[k]);
    }
    core::prepare_segments(m);
    if (!inside_limit(m)) continue;
    EXPECT_SAME_SEARCH(m, s, MixDistance::polyline);
    segment_won += exhaustive(m, s, MixDistance::polyline) < exhaustive(m, s, MixDistance::points);
  }
  EXPECT_GT(segment_won, 1000);  // the case under test really happened
}

TEST(CoarseSearch, ExactHitsOnPointsAndSegments) {
  std::mt19937 rng(3);
  for (int n : {1, 2, 3, 4, 5, 15, 16, 17, 31, 32, 33, core::kMaxPoints}) {
    const core::Motion m = random_motion(rng, n, 0, 300);
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(core::distance_to_motion(m, m.point[k], MixDistance::points), 0u) << n << " " << k;
      EXPECT_EQ(core::distance_to_motion(m, m.point[k], MixDistance::polyline), 0u)
          << n << " " << k;
      if (k + 1 < n) {
        // A segment's midpoint (rounded to a Q16 step): on the polyline but
        // for the rounding of the foot (t in Q24, one Q16 step per finger).
        core::Sensors mid{};
        for (int f = 0; f < core::kFingers; ++f)
          mid[f] = core::Q16::from_raw((m.point[k][f].raw + m.point[k + 1][f].raw) / 2);
        EXPECT_SAME_SEARCH(m, mid, MixDistance::polyline);
        EXPECT_LE(core::distance_to_motion(m, mid, MixDistance::polyline), 16u);
      }
    }
  }
}

// Points in the corners of the sensor range, S in the opposite ones: the
// largest coarse distances (5 x 16384^2) and thresholds the int32 lanes hold.
TEST(CoarseSearch, PointsAndSensorsAtTheLimits) {
  core::Motion m;
  m.point_count = 6;
  const std::int32_t hi = kLimit, lo = -kLimit;
  const std::int32_t corners[6][5] = {{hi, hi, hi, hi, hi}, {lo, lo, lo, lo, lo},
                                      {hi, lo, hi, lo, hi}, {hi, hi, hi, hi, hi},
                                      {lo, hi, lo, hi, lo}, {0, hi, lo, 0, hi}};
  for (int k = 0; k < 6; ++k)
    for (int f = 0; f < core::kFingers; ++f) m.point[k][f] = core::Q16::from_raw(corners[k][f]);
  core::prepare_segments(m);
#if GLOVEBRIDGE_COARSE_SEARCH
  ASSERT_EQ(m.coarse_count, 6);
#endif
  for (int k = 0; k < 6; ++k) {
    core::Sensors s{};
    for (int f = 0; f < core::kFingers; ++f) s[f] = core::Q16::from_raw(-corners[k][f]);
    for (const auto how : {MixDistance::polyline, MixDistance::points})
      EXPECT_SAME_SEARCH(m, s, how);
  }
  // One point, S in the far corner: the longest distance there is.
  core::Motion one;
  one.point_count = 1;
  one.point[0].fill(core::Q16::from_raw(hi));
  core::prepare_segments(one);
  core::Sensors far{};
  far.fill(core::Q16::from_raw(lo));
  const std::uint32_t d = core::distance_to_motion(one, far, MixDistance::polyline);
  EXPECT_EQ(d, exhaustive(one, far, MixDistance::polyline));
  EXPECT_NEAR(d / 65536.0, 1024 * std::sqrt(5.0), 1e-4);
  std::mt19937 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const core::Motion r = random_motion(rng, 1 + i % core::kMaxPoints, i % 2 ? 512 : -512, 40);
    core::Sensors s = random_sensors(rng, -600, 600);  // clamped to the limit by random_sensors
    for (const auto how : {MixDistance::polyline, MixDistance::points})
      EXPECT_SAME_SEARCH(r, s, how);
  }
}

// S beyond the limit never comes out of normalise(), but distance_to_motion is
// public: such an S takes the chunk search, with the exhaustive result.
TEST(CoarseSearch, SensorsBeyondTheLimitStillGetTheExactDistance) {
  std::mt19937 rng(9);
  const core::Motion m = random_motion(rng, 20, 0, 400);
  for (const std::int32_t v : {kLimit + 1, -kLimit - 1, INT32_MAX, INT32_MIN + 1, 1 << 30}) {
    core::Sensors s = random_sensors(rng, -100, 100);
    s[static_cast<std::size_t>(v & 3)] = core::Q16::from_raw(v);
    for (const auto how : {MixDistance::polyline, MixDistance::points})
      EXPECT_EQ(core::distance_to_motion(m, s, how), exhaustive(m, s, how)) << v;
  }
}

TEST(CoarseSearch, AllPointsTheSame) {
  core::Motion m;
  m.point_count = 9;
  for (int k = 0; k < 9; ++k) m.point[k].fill(core::Q16::from_int(40));
  core::prepare_segments(m);
  std::mt19937 rng(11);
  for (int i = 0; i < 500; ++i) {
    const core::Sensors s = random_sensors(rng, -512, 512);
    for (const auto how : {MixDistance::polyline, MixDistance::points})
      EXPECT_SAME_SEARCH(m, s, how);
  }
  EXPECT_EQ(core::distance_to_motion(m, m.point[0], MixDistance::polyline), 0u);
}

TEST(CoarseSearch, EmptyMotion) {
  core::Motion m;
  core::prepare_segments(m);
  EXPECT_EQ(core::distance_to_motion(m, core::Sensors{}, MixDistance::polyline), UINT32_MAX);
}

TEST(IntMath, SqrtAboveIsJustAboveTheRoot) {
  std::vector<std::uint32_t> v = {
      0,        1,          2,           3,          4,   5,     8,     9,
      15,       16,         17,          255,        256, 65535, 65536, (1u << 29) - 1,
      1u << 29, 335544320u, 0x7FFFFFFFu, 0xFFFFFFFFu};
  for (std::uint32_t r = 1; r < 70000; r += 97) {
    v.push_back(r * r - 1);
    v.push_back(r * r);
  }
  std::mt19937 rng(13);
  for (int i = 0; i < 200000; ++i) v.push_back(rng() >> (rng() % 32));
  for (const std::uint32_t x : v) {
    const std::uint64_t above = core::sqrt_above32<8>(x), root = core::isqrt64(x);
    ASSERT_GT(above * above, x) << x;  // strictly above sqrt(x)
    ASSERT_LE(above, root + 2 + root / 5000) << x;
    // The microcontroller's 64-entry table (GLOVEBRIDGE_SQRT_TABLE_BITS 6).
    const std::uint64_t above6 = core::sqrt_above32<6>(x);
    ASSERT_GT(above6 * above6, x) << x;
    ASSERT_LE(above6, root + 2 + root / 900) << x;
  }
}

// The table start is above the root, by the ratios int_math.hpp states, for
// both table sizes a build may have.
template <int Bits>
void expect_table_start_bounds(double small_ratio, double ratio_from_2_16) {
  std::mt19937_64 rng(Bits);
  std::vector<std::uint64_t> v = {~0ull, ~0ull - 1, 1ull << 63};
  for (std::uint64_t x = 1; x < 70000; ++x) v.push_back(x);
  for (int i = 0; i < 300000; ++i) v.push_back(rng() >> (rng() % 64));
  for (const std::uint64_t x : v) {
    const std::uint64_t s = core::sqrt_table_start<Bits>(x);
    const double root = std::sqrt(static_cast<double>(x));
    // At or above sqrt(x): at least its ceiling (r r <= x fits 64 bits; no
    // 128-bit product on 32-bit ARM, where these tests run too).
    const std::uint64_t r = core::isqrt64(x);
    ASSERT_GE(s, r + (r * r < x ? 1 : 0)) << x;
    if (x >= (1u << Bits)) {
      ASSERT_LE(s, small_ratio * root) << x;
    }
    if (x >= 65536) {
      ASSERT_LE(s, ratio_from_2_16 * root) << x;
    }
  }
}

TEST(IntMath, TableStartIsCloseAboveTheRoot) {
  expect_table_start_bounds<8>(1.063, 1.013);
  expect_table_start_bounds<6>(1.125, 1.037);
}

TEST(IntMath, IsqrtFromAnyStartAboveTheRoot) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t v = rng() >> (rng() % 64);
    const std::uint64_t root = core::isqrt64(v);
    const std::uint64_t start = root + (i % 3 == 0 ? 0 : rng() % (root + 2));
    ASSERT_EQ(core::isqrt64_from(v, start > 0 ? start : 1), root) << v << " from " << start;
  }
}

TEST(IntMath, IsqrtNearIsTheFloorRootEverywhere) {
  std::vector<std::uint64_t> v = {0,
                                  1,
                                  2,
                                  3,
                                  4,
                                  255,
                                  256,
                                  257,
                                  65535,
                                  65536,
                                  ~0ull,
                                  ~0ull - 1,
                                  1ull << 62,
                                  (1ull << 62) - 1,
                                  0xFFFFFFFE00000001ull};
  for (std::uint64_t r = 1; r < (1ull << 32); r = r * 3 + 1) {
    v.push_back(r * r - 1);
    v.push_back(r * r);
    v.push_back(r * r + 1);
  }
  std::mt19937_64 rng(31);
  for (int i = 0; i < 300000; ++i) v.push_back(rng() >> (rng() % 64));
  for (const std::uint64_t x : v) {
    ASSERT_EQ(core::isqrt64_near<8>(x), core::isqrt64(x)) << x;
    ASSERT_EQ(core::isqrt64_near<6>(x), core::isqrt64(x)) << x;  // the microcontroller's table
    // The multiply-only root of the targets without a divider (armhf).
    ASSERT_EQ(core::isqrt64_mul(x), core::isqrt64(x)) << x;
  }
}

// The coarse pass's bound needs R strictly above sqrt(lo), and its ranges R
// within 2 + sqrt(lo) / 900 of the root, on every target's choice.
TEST(IntMath, RootAboveIsAboveAndClose) {
  std::mt19937_64 rng(20261226);
  std::vector<std::uint32_t> v = {0, 1, 2, 3, 4, 255, 256, 65535, 65536, 0xFFFFFFFFu};
  for (std::uint64_t r = 1; r < 65536; r = r * 3 + 1)
    for (const std::uint64_t x : {r * r - 1, r * r, r * r + 1})
      v.push_back(static_cast<std::uint32_t>(x));
  for (int i = 0; i < 200000; ++i)
    v.push_back(static_cast<std::uint32_t>(rng() >> (32 + rng() % 32)));
  for (const std::uint32_t x : v) {
    const std::uint64_t r = core::root_above32(x), root = core::isqrt64(x);
    ASSERT_GT(r * r, std::uint64_t{x}) << x;
    ASSERT_LE(r, root + 2 + root / 900) << x;
  }
}

// The segment search's division by a stored reciprocal (armhf, Cortex-M4)
// must give the quotient n / d exactly, as the 64-bit division elsewhere.
TEST(IntMath, DivisionByReciprocalIsExact) {
  std::mt19937_64 rng(20261223);
  long compared = 0;
  auto check = [&](std::uint64_t n, std::uint32_t d) {
    ASSERT_EQ(core::divide_by_reciprocal(n, d, core::reciprocal32(d)), n / d) << n << " / " << d;
    ++compared;
  };
  std::vector<std::uint32_t> divisors = {1, 2, 3, 5, 7, 0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu};
  for (int b = 1; b < 32; ++b)
    for (const std::uint32_t d : {(1u << b) - 1, 1u << b, (1u << b) + 1}) divisors.push_back(d);
  for (int i = 0; i < 20000; ++i)
    divisors.push_back(static_cast<std::uint32_t>(rng() >> (32 + rng() % 32)) | 1u);
  for (const std::uint32_t d : divisors) {
    const std::uint64_t top = std::uint64_t{d} << 32;  // n < d 2^32
    for (const std::uint64_t n :
         {std::uint64_t{0}, std::uint64_t{d} - 1, std::uint64_t{d}, top - 1, top - d, top / 2 + 1})
      check(n, d);
    for (int j = 0; j < 20; ++j) check(rng() % top, d);
    // The search's own: a projection below d^2 and t's numerator below d 2^24.
    const std::uint64_t sq = std::uint64_t{d} * d;
    if (d < (1u << 29)) {
      for (int j = 0; j < 20; ++j) check(rng() % sq, d);
      check(sq - 1, d);
      check((std::uint64_t{d} << 24) - 1, d);
    }
    // Multiples and their neighbours, where a low estimate shows.
    for (int j = 0; j < 10; ++j) {
      const std::uint64_t q = rng() % (std::uint64_t{1} << 32);
      const std::uint64_t n = q * d;
      for (const std::uint64_t v : {n, n - 1, n + 1})
        if (v < top) check(v, d);
    }
  }
  EXPECT_GT(compared, 1'000'000);
}

// The step's divisions where nothing divides in hardware (armhf: Divisor32,
// under MulDivisor64) must be exact for every 64-bit numerator and 32-bit
// divisor; the truth is the compiler's own division (libgcc's on armhf).
TEST(IntMath, DivisionWithoutADividerIsExact) {
  std::mt19937_64 rng(20261224);
  long compared = 0;
  auto check = [&](std::uint64_t n, const core::Divisor32& v) {
    ASSERT_EQ(core::divide(n, v), n / v.d) << n << " / " << v.d;
    ++compared;
  };
  std::vector<std::uint32_t> divisors = {1,           2,           3,           5,          7,
                                         0xFFFFFFFFu, 0x80000000u, 0x80000001u, 0x7FFFFFFFu};
  for (int b = 1; b < 32; ++b)
    for (const std::uint32_t d : {(1u << b) - 1, 1u << b, (1u << b) + 1}) divisors.push_back(d);
  for (int i = 0; i < 20000; ++i)
    divisors.push_back(static_cast<std::uint32_t>(rng() >> (32 + rng() % 32)) | 1u);
  for (const std::uint32_t d : divisors) {
    const core::Divisor32 v = core::make_divisor32(d);
    // The reciprocal 0 to 2 units below floor(2^63 / (d 2^s)) (2^32 - 1 at
    // most): the estimate's bound rests on it. In 64 bits: dn r is at most
    // 2^63, and above 2^63 - 3 dn.
    const std::uint64_t dn = std::uint64_t{d} << (31 - v.shift);
    const auto off = static_cast<std::int64_t>(dn * v.r - (std::uint64_t{1} << 63));
    ASSERT_LE(off, 0) << d;
    ASSERT_GT(off, -static_cast<std::int64_t>(3 * dn)) << d;
    for (const std::uint64_t n :
         {std::uint64_t{0}, std::uint64_t{1}, ~std::uint64_t{0}, ~std::uint64_t{0} - 1,
          std::uint64_t{d}, std::uint64_t{d} - 1, std::uint64_t{1} << 46, std::uint64_t{1} << 63})
      check(n, v);
    for (int j = 0; j < 20; ++j) check(rng() >> (rng() % 64), v);
    for (int j = 0; j < 5; ++j) {  // multiples and their neighbours
      const std::uint64_t n = (rng() % (~std::uint64_t{0} / d)) * d;
      for (const std::uint64_t m : {n, n - 1, n + 1}) check(m, v);
    }
  }
  EXPECT_GT(compared, 500'000);
}

// The step's divisions by a divisor of any size below 2^61: the multiply-only
// MulDivisor64 (what Divisor64 is where nothing divides in hardware, armhf;
// tested here on every target) and Divisor64 as built, against the compiler's
// division.
TEST(IntMath, DivisionByA64BitDivisorIsExact) {
  std::mt19937_64 rng(20261225);
  long compared = 0;
  std::vector<std::uint64_t> divisors = {
      1, 2, 3, 0xFFFFFFFFull, 0x100000000ull, 0x100000001ull, (1ull << 61) - 1, 10000ull << 16};
  for (int b = 1; b < 61; ++b)
    for (const std::uint64_t d : {(1ull << b) - 1, 1ull << b, (1ull << b) + 1})
      divisors.push_back(d);
  for (int i = 0; i < 20000; ++i) divisors.push_back((rng() >> (3 + rng() % 61)) | 1u);
  for (const std::uint64_t d : divisors) {
    const core::MulDivisor64 v = core::make_mul_divisor64(d);
    const core::Divisor64 built = core::make_divisor64(d);
    auto check = [&](std::uint64_t n) {
      ASSERT_EQ(core::divide(n, v), n / d) << n << " / " << d;
      ASSERT_EQ(core::divide(n, built), n / d) << n << " / " << d;
      ++compared;
    };
    for (const std::uint64_t n : {std::uint64_t{0}, std::uint64_t{1}, ~std::uint64_t{0}, d, d - 1,
                                  d + 1, std::uint64_t{1} << 63})
      check(n);
    for (int j = 0; j < 20; ++j) check(rng() >> (rng() % 64));
    for (int j = 0; j < 5; ++j) {  // multiples and their neighbours
      const std::uint64_t n = (rng() % (~std::uint64_t{0} / d)) * d;
      for (const std::uint64_t m : {n, n - 1, n + 1}) check(m);
    }
  }
  EXPECT_GT(compared, 500'000);
}

}  // namespace glovebridge::core
