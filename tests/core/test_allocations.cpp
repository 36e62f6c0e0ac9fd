// A whole estimator step allocates nothing: every global operator new in this
// test binary is counted, and the count must not move across many steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

// The replacement operator new below allocates with malloc, so free is the
// matching release; GCC's -Wmismatched-new-delete (seen at -O2 with the
// sanitizers) cannot see through the replacement and warns about the pairing.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace glovebridge;

TEST(Allocations, CounterSeesAllocations) {
  const long before = g_allocations;
  auto* v = new std::vector<int>(100);  // the counter itself must work
  delete v;
  EXPECT_GE(g_allocations - before, 2);
}

TEST(Allocations, EstimatorStepAllocatesNothing) {
  for (auto method : {model::Method::mixed, model::Method::baseline}) {
    auto spec = test_models::curved_model(8, 64, 1);
    spec.method = method;
    spec.clamp_cubics = true;
    auto res = model::compile(spec);
    ASSERT_TRUE(res.ok());
    core::Estimator est(res.model);
    core::Output out;
    core::Counts c{};
    const long before = g_allocations;
    for (int i = 0; i < 10000; ++i) {
      for (int f = 0; f < 5; ++f) c[f] = static_cast<std::uint16_t>((i * 37 + f * 811) % 4096);
      est.step(c, out);
    }
    EXPECT_EQ(g_allocations - before, 0);
  }
}
