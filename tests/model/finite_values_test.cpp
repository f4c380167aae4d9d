// A non-finite mu, k, p or x0 is an InputError naming the field and the age,
// also where no quadrature node sees it (a = 0, the end of the age axis).
#include <gtest/gtest.h>

#include "input_error.h"
#include "paper_model.h"
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>

namespace yieldtrack {
namespace {

using testing::input_error;

// sqrt(a - 1e-12) is NaN at a = 0 only (Gauss nodes are never at a = 0).
TEST(FiniteValues, NanMortalityAtAgeZeroIsAnInputError) {
  ModelSpec spec = testing::paper_spec();
  spec.mortality = testing::formula_spec("mu + 0*sqrt(a - 1e-12)", "model.mortality");
  const InputError e = input_error([&] { build_model(spec); });
  EXPECT_EQ(e.field(), "model.mortality");
  EXPECT_EQ(e.value(), "nan at a = 0");
}

// A function whose enclosure is finite on [0, A] is proven finite without a
// sample; one whose enclosure is not is sampled (and a NaN found is an error).
TEST(FiniteValues, EnclosureProvesFinitenessElseTheAgesAreSampled) {
  int calls = 0;
  const auto counted = [&calls](double a) { return ++calls, 1 + a; };
  const AgeFunction bounded =
      AgeFunction::callable(counted, "1 + a", {}, [](double from, double to) {
        return Interval{1 + from, 1 + to, true};
      });
  require_finite_on_ages(bounded, 2.0, "f");
  EXPECT_EQ(calls, 0);
  const AgeFunction unbounded = AgeFunction::callable(counted, "1 + a", {}, [](double, double) {
    return std::optional<Interval>(Interval::entire());
  });
  require_finite_on_ages(unbounded, 2.0, "f");
  EXPECT_EQ(calls, 1025);
  const InputError e = input_error([] {
    require_finite_on_ages(AgeFunction::formula("1/(a - 1)", {}, "f"), 2.0, "model.birth_kernel");
  });
  EXPECT_EQ(e.value(), "inf at a = 1");
}

TEST(FiniteValues, InfiniteKernelAtTheEndIsAnInputError) {
  ModelSpec spec = testing::paper_spec(false);
  spec.birth_kernel = testing::formula_spec("2*a*(2-a) + 1/(2-a) - 1/(2-a)", "model.birth_kernel");
  const InputError e = input_error([&] { build_model(spec); });
  EXPECT_EQ(e.field(), "model.birth_kernel");
  EXPECT_NE(e.value().find("at a = 2"), std::string::npos) << e.value();
}

TEST(FiniteValues, NanInitialProfileIsAnInputError) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const AgeFunction x0 = AgeFunction::formula("exp(-a) + 0*sqrt(a - 1e-12)", {}, "initial_profile");
  const InputError error = input_error([&] { check_a3(e, x0); });
  EXPECT_EQ(error.field(), "initial_profile");
  EXPECT_EQ(error.value(), "nan at a = 0");
}

TEST(FiniteValues, A1ReportsANanWithItsAge) {
  AgeModel model = build_model(testing::paper_spec());
  model.mortality = AgeFunction::formula("0.1 + 0*sqrt(a - 1e-12)", {}, "mortality");
  const AssumptionCheck a1 = check_a1(model);
  EXPECT_FALSE(a1.ok);
  EXPECT_NE(a1.message.find("nan at a = 0"), std::string::npos) << a1.message;
}

}  // namespace
}  // namespace yieldtrack
