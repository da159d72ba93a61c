// Tests of include/quadflow/time_budget.h: a stage's budget, and one stage inside two budgets
// (a surface's and the model's).
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "quadflow/time_budget.h"

using quadflow::TimeBudget;
using quadflow::within;

TEST_CASE("TimeBudget: no limit is never spent and leaves no limit", "[time_budget]")
{
  const TimeBudget none(0.);
  CHECK_FALSE(none.spent());
  CHECK(none.left() == 0.);
}

TEST_CASE("TimeBudget: a spent budget leaves a tiny one, not none", "[time_budget]")
{
  const TimeBudget tiny(1e-6);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  CHECK(tiny.spent());
  CHECK(tiny.left() == TimeBudget::kSpent);
}

TEST_CASE("within: the smaller of two limits, the other when one has none", "[time_budget]")
{
  CHECK(within(3., 5.) == 3.);
  CHECK(within(5., 3.) == 3.);
  CHECK(within(0., 4.) == 4.);
  CHECK(within(4., 0.) == 4.);
  CHECK(within(0., 0.) == 0.);
  // a spent budget inside an unlimited one stays spent
  CHECK(within(TimeBudget::kSpent, 0.) == TimeBudget::kSpent);
}
