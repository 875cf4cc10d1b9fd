// The confidence model's parsing, its formula, the match memory and the held travel, against
// answers worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "edenet_localization/localize/confidence_model.hpp"
#include "edenet_localization/localize/place_filter.hpp"

namespace {

using edenet::applyConfidenceModel;
using edenet::ConfidenceFeatures;
using edenet::parseConfidenceModel;

double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

std::string errorOf(const std::string& text) {
  try {
    parseConfidenceModel(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConfidenceModel, ParsesFiveOrFourCoefficientsOrNoneAndNamesTheFault) {
  EXPECT_TRUE(parseConfidenceModel("").empty());
  EXPECT_TRUE(parseConfidenceModel("   ").empty());
  const std::vector<double> w = parseConfidenceModel(" 0.5 -1e-1  2 3.25 ");
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], 0.5);
  EXPECT_EQ(w[1], -0.1);
  EXPECT_EQ(w[3], 3.25);
  EXPECT_EQ(parseConfidenceModel("0.5 1 -2 3 7.5").size(), 5u);
  EXPECT_NE(errorOf("1 2 3").find("3 coefficients, expected 5"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3 4 5 6").find("6 coefficients"), std::string::npos);
  EXPECT_NE(errorOf("1 x 3 4").find("coefficient 'x' is not a finite number"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3 4abc").find("'4abc'"), std::string::npos);
  EXPECT_NE(errorOf("1 nan 3 4").find("'nan'"), std::string::npos);
  EXPECT_NE(errorOf("1 2 inf 4").find("'inf'"), std::string::npos);
}

TEST(ConfidenceModel, IsTheLogisticOfItsFeatures) {
  ConfidenceFeatures f;
  f.base_confidence = 0.8;
  f.match_mean = 0.3;
  f.held_m = 50.0;
  static_assert(edenet::kHeldCapM == 100.0, "the expectations below count held travel to 100 m");
  EXPECT_EQ(applyConfidenceModel({}, f), 0.8);  // no model: the base as it is
  // Identity: logit then sigmoid.
  EXPECT_NEAR(applyConfidenceModel({0.0, 1.0, 0.0, 0.0}, f), 0.8, 1e-12);
  // 0.5 + 2 logit(0.8) - 4 x 0.3 + 1 x 50 / 100.
  EXPECT_NEAR(applyConfidenceModel({0.5, 2.0, -4.0, 1.0}, f), sigmoid(0.5 + 2.0 * std::log(4.0) - 1.2 + 0.5), 1e-12);
  // The fifth coefficient weighs the match gap; four coefficients leave it out.
  f.match_gap = -0.1;
  EXPECT_NEAR(applyConfidenceModel({0.5, 2.0, -4.0, 1.0, 10.0}, f),
              sigmoid(0.5 + 2.0 * std::log(4.0) - 1.2 + 0.5 - 1.0), 1e-12);
  EXPECT_NEAR(applyConfidenceModel({0.5, 2.0, -4.0, 1.0}, f), sigmoid(0.5 + 2.0 * std::log(4.0) - 1.2 + 0.5), 1e-12);
  f.match_gap = 0.0;
  // Held beyond the cap counts as the cap; a negative held (never produced) as none.
  f.held_m = 160.0;
  EXPECT_NEAR(applyConfidenceModel({0.0, 0.0, 0.0, 2.0}, f), sigmoid(2.0), 1e-12);
  f.held_m = -3.0;
  EXPECT_NEAR(applyConfidenceModel({0.0, 0.0, 0.0, 2.0}, f), 0.5, 1e-12);
  // A base of exactly 0 or 1 (the knots reach both) is clamped: the logit stays finite.
  f.base_confidence = 1.0;
  EXPECT_NEAR(applyConfidenceModel({0.0, 1.0, 0.0, 0.0}, f), 0.999, 1e-12);
  f.base_confidence = 0.0;
  EXPECT_NEAR(applyConfidenceModel({0.0, 1.0, 0.0, 0.0}, f), 0.001, 1e-12);
}

TEST(ConfidenceModel, MatchMemoryIsAnExponentialAverageOverTravel) {
  edenet::MatchMemory m;
  m.add(5.0, 0.4);  // the first value after a reset is the mean, whatever the travel
  EXPECT_EQ(m.mean(), 0.4);
  m.add(0.0, 1.0);  // no travel: no weight
  EXPECT_EQ(m.mean(), 0.4);
  m.add(edenet::kMatchMemoryM, 1.0);  // one memory length: 1 - 1/e of the way
  EXPECT_NEAR(m.mean(), 0.4 + (1.0 - std::exp(-1.0)) * 0.6, 1e-12);
  m.add(-2.0, 5.0);  // negative travel (never produced) counts as none
  EXPECT_NEAR(m.mean(), 0.4 + (1.0 - std::exp(-1.0)) * 0.6, 1e-12);
  m.reset();
  m.add(0.1, 0.25);
  EXPECT_EQ(m.mean(), 0.25);
}

TEST(ConfidenceModel, MatchMemoryStartsFromItsPriorWorthItsTravel) {
  edenet::MatchMemory m;
  const double prior_m = 10.0;
  m.reset(0.5, prior_m);
  EXPECT_EQ(m.mean(), 0.5);  // nothing seen yet: the prior
  m.add(prior_m, 0.2);
  // After the prior's own worth of travel at 0.2 both weigh 1 - k, the prior decayed by k.
  const double k = std::exp(-prior_m / edenet::kMatchMemoryM);
  EXPECT_NEAR(m.mean(), (0.2 + k * 0.5) / (1.0 + k), 1e-12);
  m.add(20.0 * edenet::kMatchMemoryM, 0.2);  // long after: the prior is forgotten
  EXPECT_NEAR(m.mean(), 0.2, 1e-8);
  m.reset(0.5, 0.0);  // a prior worth nothing: the first distance is the mean again
  m.add(1.0, 0.3);
  EXPECT_EQ(m.mean(), 0.3);
}

// A drive along x at 0.1 m per update; the estimate follows it with `offset(x)` added.
double driveHeld(edenet::HeldTravel* h, double from, double to, double (*offset)(double), double baseline = 10.0) {
  double held = 0.0;
  for (double x = from + 0.1; x <= to + 1e-9; x += 0.1) held = h->update(0.1, x + offset(x), 0.0, 3.0, baseline);
  return held;
}
double none(double) { return 0.0; }
// From x = 20 on, the estimate falls behind by 0.45 m per metre driven: no update jumps
// (0.045 m against 0.1 + 3 m allowed), 4 m behind by x = 28.9.
double slip(double x) { return x <= 20.0 ? 0.0 : -std::min(0.45 * (x - 20.0), 4.0); }

TEST(ConfidenceModel, HeldTravelCountsTheTravelWhileThePlaceMovesAsTheOdometry) {
  edenet::HeldTravel h;
  EXPECT_EQ(h.update(1.0, 0.0, 0.0, 3.0, 10.0), 0.0);  // the first place has held over nothing
  EXPECT_NEAR(driveHeld(&h, 0.0, 30.0, none), 30.0, 1e-9);
  // A jump further than the travel plus the radius: a new place.
  EXPECT_EQ(h.update(0.1, 30.1 + 3.2, 0.0, 3.0, 10.0), 0.0);
  EXPECT_NEAR(h.update(0.1, 30.2 + 3.2, 0.0, 3.0, 10.0), 0.1, 1e-12);
  h.reset();
  EXPECT_EQ(h.update(0.1, 0.0, 0.0, 3.0, 10.0), 0.0);
}

TEST(ConfidenceModel, HeldTravelBreaksOnASlowSlipAgainstTheOdometry) {
  edenet::HeldTravel h;
  h.update(0.0, 0.0, 0.0, 3.0, 10.0);
  // Over the last 10 m the estimate moved 10 - 0.45 (x - 20) m: more than 3 m short of the
  // travel once x - 20 > 6.67, i.e. at x = 26.7, where the hold restarts from nothing.
  EXPECT_NEAR(driveHeld(&h, 0.0, 26.6, slip), 26.6, 1e-9);
  EXPECT_EQ(h.update(0.1, 26.7 + slip(26.7), 0.0, 3.0, 10.0), 0.0);
  // Its last 1 m of slip is within the new hold's tolerance; 4 m behind, it moves with the
  // drive again and holds from there.
  EXPECT_NEAR(driveHeld(&h, 26.7, 40.0, slip), 13.3, 1e-6);
  // The same slip with baseline 0 (filter_hold_baseline_m off): only jumps break a place.
  edenet::HeldTravel jumps_only;
  jumps_only.update(0.0, 0.0, 0.0, 3.0, 0.0);
  EXPECT_NEAR(driveHeld(&jumps_only, 0.0, 40.0, slip, 0.0), 40.0, 1e-6);
}

TEST(ConfidenceModel, HeldTravelOfAPinnedPlaceGrowsFromThePin) {
  edenet::HeldTravel h;
  h.pin(0.0, 0.0, edenet::kHeldCapM);
  EXPECT_EQ(h.held(), edenet::kHeldCapM);
  EXPECT_NEAR(h.update(1.0, 1.0, 0.0, 3.0, 10.0), edenet::kHeldCapM + 1.0, 1e-12);
  EXPECT_EQ(h.update(1.0, 6.0, 0.0, 3.0, 10.0), 0.0);  // the evidence moved it away
}

TEST(ConfidenceModel, TheShippedDefaultParses) {
  EXPECT_EQ(parseConfidenceModel(edenet::kDefaultConfidenceModel).size(), 5u);
  EXPECT_EQ(edenet::FilterConfig().confidence_model, parseConfidenceModel(edenet::kDefaultConfidenceModel));
}

}  // namespace
