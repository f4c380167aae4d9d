// Closed loops on 8 threads that share one model, equilibrium, exact plant
// and formula reference give bit for bit the serial results (a formula's
// parser shared between threads made them differ by up to 1e-3).
#include <gtest/gtest.h>

#include "tests/concurrency/formula_model.h"
#include "tests/concurrency/parallel.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack {
namespace {

constexpr int kLoopThreads = 8;
constexpr int kLoopsPerThread = 100;

struct Shared {
  AgeModel model = testing::formula_model();
  Equilibrium eq = Equilibrium::compute(model);
  AgeFunction x0 = AgeFunction::formula("exp(-1.1*a)*(1.2 + 0.1*cos(3*a))", {}, "x0");
  CharacteristicsPlant plant{eq, x0, 4.0};
  ReferencePtr reference = make_formula_reference("1 + 0.2*sin(2*t)", "0.4*cos(2*t)", {},
                                                  {ReferenceTail::Kind::kUnbounded, 4.0});
};

ClosedLoopResult loop(const Shared& shared, int i) {
  ControllerOptions controller;
  controller.gains = {1.0 + 0.02 * i, 4.0, 8.0};
  controller.observer_initial = {0.0, 0.5};
  return simulate_closed_loop(shared.plant, *shared.reference, controller, {0.5, 1.5},
                              {4.0, 0.05, 1e-9});
}

TEST(ClosedLoopConcurrency, EightThreadsSharingAPlantGiveTheSerialResultsBitForBit) {
  const Shared shared;
  const int count = kLoopThreads * kLoopsPerThread;
  const std::function<ClosedLoopResult(int)> job = [&](int i) { return loop(shared, i); };
  const auto serial = testing::run_serially(count, job);
  const auto parallel = testing::run_in_parallel(kLoopThreads, count, job);
  int differing = 0;
  for (int i = 0; i < count; ++i)
    if (parallel[i].y != serial[i].y || parallel[i].dilution != serial[i].dilution ||
        parallel[i].y_ref != serial[i].y_ref)
      ++differing;
  EXPECT_EQ(differing, 0) << "of " << count << " closed loops";
  // The loops differ from each other (the gains matter), so equality is not vacuous.
  EXPECT_NE(serial.front().y, serial.back().y);
}

TEST(ClosedLoopConcurrency, ModelsAndPlantsBuiltOnManyThreadsMatchTheSerialOnes) {
  const Shared shared;
  struct Built {
    double dilution = 0;
    std::vector<double> y;
  };
  const std::function<Built(int)> job = [&](int i) {
    const Equilibrium eq = Equilibrium::compute(shared.model);
    const CharacteristicsPlant plant(eq, shared.x0, 1.0 + 0.25 * (i % 4));
    std::vector<double> y;
    for (int j = 0; j <= 20; ++j) y.push_back(plant.free_output(plant.horizon() * j / 20));
    return Built{eq.dilution(), y};
  };
  const auto serial = testing::run_serially(2 * kLoopThreads, job);
  const auto parallel = testing::run_in_parallel(kLoopThreads, 2 * kLoopThreads, job);
  for (int i = 0; i < 2 * kLoopThreads; ++i) {
    EXPECT_EQ(parallel[i].dilution, serial[i].dilution) << i;
    EXPECT_EQ(parallel[i].y, serial[i].y) << i;
  }
}

}  // namespace
}  // namespace yieldtrack
