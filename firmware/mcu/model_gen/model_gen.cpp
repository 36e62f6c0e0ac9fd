// Writes a compiled model as C++ for the microcontroller build (firmware/mcu):
//   mcu_model_gen [model.gbm] > mcu_model_data.cpp
// With no file it takes the compiled-in default model. The output defines
// glovebridge::mcu::kModel, built by a constexpr function so that it is
// constant-initialised (constinit) and lands in flash, and kCases: inputs with
// the outputs this host's core computes for them, for the MCU build to match.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/eq4.hpp"
#include "glovebridge/model/model_file.hpp"
#include "mcu_capacity.hpp"

namespace {

using namespace glovebridge;

// The capacities the MCU build is compiled with (firmware/mcu/mcu_capacity.hpp).
constexpr int kMcuMotions = GLOVEBRIDGE_MCU_MAX_MOTIONS;
constexpr int kMcuPoints = GLOVEBRIDGE_MCU_MAX_POINTS;
constexpr int kMcuMaps = GLOVEBRIDGE_MCU_MAX_MAPS;
constexpr bool kMcuPaper = GLOVEBRIDGE_MCU_PAPER_METHODS != 0;
constexpr int kCaseCount = 40;  // must match mcu_model.hpp

// Prints "  set(lhs, {r0, r1, ...});" for an array of Fixed or of raw integers,
// its first `count` entries (all by default: per-motion arrays are sized by
// the host core's capacity and print only the MCU's).
template <typename Array>
void print_set(const char* lhs, const Array& a, std::size_t count = SIZE_MAX) {
  std::printf("  set(%s, {", lhs);
  for (std::size_t i = 0; i < std::min(count, a.size()); ++i) {
    long v;
    if constexpr (requires { a[i].raw; })
      v = static_cast<long>(a[i].raw);
    else
      v = static_cast<long>(a[i]);
    std::printf("%s%ld", i ? ", " : "", v);
  }
  std::printf("});\n");
}

// The check inputs. Cases 0..15 spread over the 12-bit range with phases that
// differ per finger, plus the two ends and one out-of-range count (which sets
// the clamp flag): mostly far from every trajectory. The rest lie on the
// trajectories, between two points (eq. 4 inverted), where the mix ratios and
// the distance search are most sensitive to the model's numbers.
constexpr int kSweepCases = 16;

core::Counts case_counts(int i, const core::Model& m) {
  core::Counts c{};
  if (i < kSweepCases) {
    for (int f = 0; f < core::kFingers; ++f) {
      int v = (i * 263 * (f + 1) + 811 * f) % (core::kMaxCount + 1);
      if (i == 0) v = 0;
      if (i == 1) v = core::kMaxCount;
      if (i == 2 && f == 2) v = 5000;
      c[f] = static_cast<std::uint16_t>(v);
    }
    return c;
  }
  const int k = i - kSweepCases;
  const int per_motion = (kCaseCount - kSweepCases) / m.motion_count;
  const core::Motion& mo = m.motion[(k / per_motion) % m.motion_count];
  const int n = mo.point_count;
  const int a = (k % per_motion) * (n - 1) / per_motion;
  const int b = a + 1 < n ? a + 1 : a;
  model::Calibration cal;  // the compiled calibration, exact in double
  for (int f = 0; f < core::kFingers; ++f) {
    cal.gain[f] = core::to_double(m.calibration.gain[f]);
    cal.offset[f] = core::to_double(m.calibration.offset[f]);
  }
  for (int f = 0; f < core::kFingers; ++f) {
    const double s = 0.6 * core::to_double(mo.point[a][f]) + 0.4 * core::to_double(mo.point[b][f]);
    c[f] = model::eq4_count(cal, f, s);
  }
  return c;
}

int run(int argc, char** argv) {
  const model::ModelSpec spec = argc > 1 ? model::read_model_file(argv[1]) : model::default_model();
  const model::CompileResult compiled = model::compile(spec);
  if (!compiled.ok()) {
    for (const auto& e : compiled.errors) std::fprintf(stderr, "mcu_model_gen: %s\n", e.c_str());
    return 1;
  }
  const core::Model& m = compiled.model;
  if (m.motion_count > kMcuMotions) {
    std::fprintf(stderr, "mcu_model_gen: %d motions, the MCU build holds %d\n", m.motion_count,
                 kMcuMotions);
    return 1;
  }
  if (m.map_count > kMcuMaps) {
    std::fprintf(stderr, "mcu_model_gen: %d joint maps, the MCU build holds %d\n", m.map_count,
                 kMcuMaps);
    return 1;
  }
  for (int p = 0; p < m.motion_count; ++p)
    if (m.motion[p].point_count > kMcuPoints) {
      std::fprintf(stderr, "mcu_model_gen: motion %d has %d points, the MCU build holds %d\n", p,
                   m.motion[p].point_count, kMcuPoints);
      return 1;
    }

  for (const auto& motion : m.square)
    for (const auto& row : motion)
      for (const auto w : row)
        if (w.raw != 0) {
          std::fprintf(stderr,
                       "mcu_model_gen: the model's maps have square terms, the MCU build has "
                       "none (a personal model: fit it with --no-squares)\n");
          return 1;
        }

  if (!kMcuPaper && m.method != core::Method::natural) {
    std::fprintf(
        stderr,
        "mcu_model_gen: the model uses the paper's method (%s), the MCU build runs natural "
        "models only (set GLOVEBRIDGE_MCU_PAPER_METHODS 1 in firmware/mcu/mcu_capacity.hpp)\n",
        m.method == core::Method::mixed ? "mixed" : "baseline");
    return 1;
  }

  std::printf("// Generated by firmware/mcu/model_gen/mcu_model_gen from %s; do not edit.\n",
              argc > 1 ? argv[1] : "the compiled-in default model");
  std::printf("#include \"mcu_model.hpp\"\n\nnamespace glovebridge::mcu {\nnamespace {\n\n");
  std::printf("using namespace glovebridge::core;\n\n");
  std::printf(
      "template <int F, std::size_t N>\nconstexpr void set(std::array<Fixed<F>, N>& a, "
      "std::initializer_list<std::int32_t> v) {\n  std::size_t i = 0;\n"
      "  for (const std::int32_t r : v) a[i++] = Fixed<F>::from_raw(r);\n}\n");
  std::printf(
      "template <std::size_t N>\nconstexpr void set(std::array<std::int32_t, N>& a, "
      "std::initializer_list<std::int32_t> v) {\n  std::size_t i = 0;\n"
      "  for (const std::int32_t r : v) a[i++] = r;\n}\n");
  std::printf(
      "template <std::size_t N>\n[[maybe_unused]] constexpr void set(std::array<std::int16_t, N>& "
      "a, std::initializer_list<std::int32_t> v) {\n  std::size_t i = 0;\n"
      "  for (const std::int32_t r : v) a[i++] = static_cast<std::int16_t>(r);\n}\n\n");
  std::printf("constexpr Model make_model() {\n  Model m{};\n");
  std::printf("  m.method = Method::%s;\n", m.method == core::Method::mixed     ? "mixed"
                                            : m.method == core::Method::natural ? "natural"
                                                                                : "baseline");
  std::printf("  m.distance = MixDistance::%s;\n",
              m.distance == core::MixDistance::polyline ? "polyline" : "points");
  std::printf("  m.clamp_cubics = %s;\n", m.clamp_cubics ? "true" : "false");
  print_set("m.calibration.gain", m.calibration.gain);
  print_set("m.calibration.offset", m.calibration.offset);

  std::printf("  m.motion_count = %d;\n", m.motion_count);
  char lhs[96];
  for (int p = 0; p < m.motion_count; ++p) {
    const core::Motion& mo = m.motion[p];
    std::printf("  m.motion[%d].point_count = %d;\n", p, mo.point_count);
    std::printf("  m.motion[%d].narrow = %d;\n", p, mo.narrow);
    for (int k = 0; k < mo.point_count; ++k) {
      std::snprintf(lhs, sizeof lhs, "m.motion[%d].point[%d]", p, k);
      print_set(lhs, mo.point[k]);
      std::printf("  m.motion[%d].segment_length[%d] = %ld;\n", p, k,
                  static_cast<long>(mo.segment_length[k]));
      std::printf("  m.motion[%d].segment_inverse[%d] = %luu;\n", p, k,
                  static_cast<unsigned long>(mo.segment_inverse[k]));
    }
    const int chunks = (mo.point_count + core::kChunkPoints - 1) / core::kChunkPoints;
    for (int c = 0; c < chunks; ++c) {
      std::snprintf(lhs, sizeof lhs, "m.motion[%d].chunk_centre[%d]", p, c);
      print_set(lhs, mo.chunk_centre[c]);
      std::printf("  m.motion[%d].chunk_radius[%d] = %ld;\n", p, c,
                  static_cast<long>(mo.chunk_radius[c]));
    }
#if GLOVEBRIDGE_COARSE_SEARCH
    // The search's coarse pass's Q4 points and segment reaches, for an image
    // built with the pass (the speed profile, firmware/mcu/CMakeLists.txt); the
    // size profile's Motion has no such fields, and its preprocessor skips them.
    if (mo.coarse_count == mo.point_count) {
      std::printf("#if GLOVEBRIDGE_COARSE_SEARCH\n");
      std::printf("  m.motion[%d].coarse_count = %d;\n", p, mo.coarse_count);
      for (int g = 0; g < (mo.point_count + 3) / 4; ++g) {
        std::snprintf(lhs, sizeof lhs, "m.motion[%d].coarse[%d]", p, g);
        print_set(lhs, mo.coarse[g]);
      }
      std::snprintf(lhs, sizeof lhs, "m.motion[%d].coarse_reach", p);
      print_set(lhs, mo.coarse_reach, static_cast<std::size_t>(mo.point_count));
      std::printf("#endif\n");
    }
#endif
    for (int f = 0; kMcuPaper && f < core::kFingers; ++f)
      for (int s = 0; s < core::kCubicSlots; ++s) {
        const core::Cubic& cu = mo.cubic[f][s];
        std::snprintf(lhs, sizeof lhs, "m.motion[%d].cubic[%d][%d].a", p, f, s);
        print_set(lhs, cu.a);
        std::printf("  m.motion[%d].cubic[%d][%d].s_min = Q16::from_raw(%ld);\n", p, f, s,
                    static_cast<long>(cu.s_min.raw));
        std::printf("  m.motion[%d].cubic[%d][%d].s_max = Q16::from_raw(%ld);\n", p, f, s,
                    static_cast<long>(cu.s_max.raw));
      }
  }
  // A natural-only build's model has no room for the paper's coefficients.
  if (kMcuPaper) {
    print_set("m.dip_ratio", m.dip_ratio);
    print_set("m.dip_offset", m.dip_offset);
    print_set("m.base_a", m.base_a);
    print_set("m.base_b", m.base_b);
    print_set("m.base_c", m.base_c);
    print_set("m.base_d", m.base_d);
  }
  // The natural method's parts: each distinct map once, and which one each
  // motion blends (a key motion's variants share one).
  std::printf("  m.map_count = %d;\n", m.map_count);
  for (int p = 0; p < m.motion_count; ++p) std::printf("  m.map_of[%d] = %d;\n", p, m.map_of[p]);
  for (int p = 0; p < m.map_count; ++p)
    for (int j = 0; j < core::kJoints; ++j) {
      std::snprintf(lhs, sizeof lhs, "m.map[%d].w[%d]", p, j);
      print_set(lhs, m.map[p].w[j]);
      std::printf("  m.map[%d].bias[%d] = Q16::from_raw(%ld);\n", p, j,
                  static_cast<long>(m.map[p].bias[j].raw));
    }
  print_set("m.angle_min", m.angle_min);
  print_set("m.angle_max", m.angle_max);
  std::printf("  m.mix.sigma = Q16::from_raw(%ld);\n", static_cast<long>(m.mix.sigma.raw));
  std::printf("  m.mix.stay = Fixed<30>::from_raw(%ld);\n", static_cast<long>(m.mix.stay.raw));
  if (m.mix.reset_d2 > 0) {
    print_set("m.mix.open", m.mix.open);
    std::printf("  m.mix.reset_d2 = %lld;\n", static_cast<long long>(m.mix.reset_d2));
  }
  if (m.mix.restart[0] != 0)  // variants only
    print_set("m.mix.restart", m.mix.restart, static_cast<std::size_t>(kMcuMotions));
  std::printf("  m.smooth.enabled = %s;\n", m.smooth.enabled ? "true" : "false");
  std::printf("  m.smooth.rate_hz = %u;\n", static_cast<unsigned>(m.smooth.rate_hz));
  std::printf("  m.smooth.min_cutoff_hz = Q16::from_raw(%ld);\n",
              static_cast<long>(m.smooth.min_cutoff_hz.raw));
  std::printf("  m.smooth.beta = Q24::from_raw(%ld);\n", static_cast<long>(m.smooth.beta.raw));
  std::printf("  m.smooth.d_alpha = Fixed<30>::from_raw(%ld);\n",
              static_cast<long>(m.smooth.d_alpha.raw));
  std::printf("  return m;\n}\n\n}  // namespace\n\n");
  // constinit: a model that could not be built at compile time is an error,
  // not a silent copy into RAM at start-up.
  std::printf("constinit const Model kModel = make_model();\n\n");

  // The expected outputs, from this host's core on the same compiled model.
  core::Estimator estimator(m);
  std::printf("static_assert(kCaseCount == %d, \"mcu_model.hpp and mcu_model_gen disagree\");\n",
              kCaseCount);
  std::printf("const std::array<Case, kCaseCount> kCases = {{\n");
  for (int i = 0; i < kCaseCount; ++i) {
    const core::Counts counts = case_counts(i, m);
    core::Output out{};
    estimator.step(counts, out);
    std::printf("    {{");
    for (int f = 0; f < core::kFingers; ++f) std::printf("%s%u", f ? ", " : "", counts[f]);
    std::printf("},\n     {");
    for (int j = 0; j < core::kJoints; ++j)
      std::printf("%s%ld", j ? ", " : "", static_cast<long>(out.angle[j].raw));
    std::printf("},\n     {");
    for (int p = 0; p < kMcuMotions; ++p)
      std::printf("%s%ld", p ? ", " : "",
                  p < out.motion_count ? static_cast<long>(out.ratio[p].raw) : 0L);
    std::printf("},\n     %u},\n", out.flags);
  }
  std::printf("}};\n\n}  // namespace glovebridge::mcu\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcu_model_gen: %s\n", e.what());
    return 1;
  }
}
