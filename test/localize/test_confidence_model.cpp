// The confidence model's parsing, its formula and the match memory, against answers worked
// out by hand.
#include <gtest/gtest.h>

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

TEST(ConfidenceModel, ParsesFourCoefficientsOrNoneAndNamesTheFault) {
  EXPECT_TRUE(parseConfidenceModel("").empty());
  EXPECT_TRUE(parseConfidenceModel("   ").empty());
  const std::vector<double> w = parseConfidenceModel(" 0.5 -1e-1  2 3.25 ");
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], 0.5);
  EXPECT_EQ(w[1], -0.1);
  EXPECT_EQ(w[3], 3.25);
  EXPECT_NE(errorOf("1 2 3").find("3 coefficients, expected 4"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3 4 5").find("5 coefficients"), std::string::npos);
  EXPECT_NE(errorOf("1 x 3 4").find("coefficient 'x' is not a finite number"), std::string::npos);
  EXPECT_NE(errorOf("1 2 3 4abc").find("'4abc'"), std::string::npos);
  EXPECT_NE(errorOf("1 nan 3 4").find("'nan'"), std::string::npos);
  EXPECT_NE(errorOf("1 2 inf 4").find("'inf'"), std::string::npos);
}

TEST(ConfidenceModel, IsTheLogisticOfItsFeatures) {
  ConfidenceFeatures f;
  f.base_confidence = 0.8;
  f.match_mean = 0.3;
  f.held_m = 25.0;
  EXPECT_EQ(applyConfidenceModel({}, f), 0.8);  // no model: the base as it is
  // Identity: logit then sigmoid.
  EXPECT_NEAR(applyConfidenceModel({0.0, 1.0, 0.0, 0.0}, f), 0.8, 1e-12);
  // 0.5 + 2 logit(0.8) - 4 x 0.3 + 1 x 25 / 50.
  EXPECT_NEAR(applyConfidenceModel({0.5, 2.0, -4.0, 1.0}, f), sigmoid(0.5 + 2.0 * std::log(4.0) - 1.2 + 0.5), 1e-12);
  // Held beyond the cap counts as the cap; a negative held (never produced) as none.
  f.held_m = 80.0;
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

TEST(ConfidenceModel, TheShippedDefaultParses) {
  EXPECT_EQ(parseConfidenceModel(edenet::kDefaultConfidenceModel).size(), 4u);
  EXPECT_EQ(edenet::FilterConfig().confidence_model, parseConfidenceModel(edenet::kDefaultConfidenceModel));
}

}  // namespace
