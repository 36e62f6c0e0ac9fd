#include "glovebridge/model/method_override.hpp"

namespace glovebridge::model {
namespace {

struct Named {
  MethodOverride method;
  std::string_view name;
};
constexpr Named kNames[] = {
    {MethodOverride::as_file, "default"},           {MethodOverride::paper, "paper"},
    {MethodOverride::paper_points, "paper-points"}, {MethodOverride::baseline, "baseline"},
    {MethodOverride::equal_split, "equal-split"},
};

}  // namespace

std::optional<MethodOverride> parse_method_override(std::string_view name) {
  for (const auto& n : kNames)
    if (n.name == name) return n.method;
  return std::nullopt;
}

const char* method_override_name(MethodOverride m) {
  for (const auto& n : kNames)
    if (n.method == m) return n.name.data();
  return "?";
}

std::vector<MethodOverride> method_overrides() {
  std::vector<MethodOverride> all;
  for (const auto& n : kNames) all.push_back(n.method);
  return all;
}

ModelSpec apply_method_override(MethodOverride m, ModelSpec spec) {
  switch (m) {
    case MethodOverride::as_file:
      break;
    case MethodOverride::equal_split:
      // joint 3 = S/2, joint 1 = S/3, joint 2 = 1.5 joint 1 = S/2.
      spec.method = Method::baseline;
      spec.baseline.a.fill(0.5);
      spec.baseline.b.fill(0.0);
      spec.baseline.c.fill(2.0 / 3.0);
      spec.baseline.d.fill(0.0);
      break;
    case MethodOverride::baseline:
      spec.method = Method::baseline;
      break;
    case MethodOverride::paper:
    case MethodOverride::paper_points:
      spec.method = Method::mixed;
      spec.distance = m == MethodOverride::paper ? MixDistance::polyline : MixDistance::points;
      spec.clamp_cubics = false;
      spec.dip = DipCoupling{};  // eq. 3: 2/3, 0
      break;
  }
  return spec;
}

}  // namespace glovebridge::model
