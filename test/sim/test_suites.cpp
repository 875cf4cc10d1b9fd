// The shipped suite definitions pass the suite checker, and the checker really rejects a
// suite whose training worlds overlap its test worlds or whose runs are too short.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

int runCheck(const std::string& files) {
  const std::string cmd = "/usr/bin/python3 " EDENET_SOURCE_DIR "/scripts/generate_suite.py --check " + files + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

// `extra_run`: one more run line (a yaml flow mapping), e.g. a reverse-direction run;
// `map_fields`: more fields of the map run (", key: value").
std::string writeSuite(const std::string& name, const std::string& worlds_line, double length,
                       const std::string& extra_run = "", const std::string& map_fields = "") {
  char dir[] = "/tmp/edenet_suite_XXXXXX";
  const std::string path = std::string(mkdtemp(dir)) + "/" + name + ".yaml";
  std::ofstream f(path);
  f << "suite: " << name << "\nversion: 1\nsensor: grounded\nroute_length_m: 6000\n" << worlds_line << "\nruns:\n";
  const char* runs[][3] = {{"m", "map", "sunny"}, {"a", "query", "sunny"}, {"b", "query", "rainy"}, {"c", "query", "snowy"}};
  for (auto& r : runs)
    f << "  - {name: " << r[0] << ", role: " << r[1] << ", condition: " << r[2] << ", lane_offset_m: "
      << (r[0][0] == 'a' ? 3.5 : 0.0) << ", speed_mps: 8, gps: rtk, run_seed: 1, start_m: 100, length_m: " << length
      << (r[1][0] == 'm' ? map_fields : "") << "}\n";
  if (!extra_run.empty()) f << "  - " << extra_run << "\n";
  return path;
}

void removeSuite(const std::string& path) {
  std::remove(path.c_str());
  rmdir(path.substr(0, path.rfind('/')).c_str());
}

}  // namespace

TEST(Suites, ShippedSuitesAreValidAndDisjoint) {
  EXPECT_EQ(runCheck(EDENET_SOURCE_DIR "/config/suites/*.yaml"), 0);
}

TEST(Suites, CheckerRejectsOverlappingWorldsAndShortRuns) {
  const std::string good = writeSuite("good_v1", "test_worlds: [1]\ntrain_worlds: [2]", 2500);
  const std::string overlap = writeSuite("overlap_v1", "test_worlds: [1, 3]\ntrain_worlds: [3]", 2500);
  const std::string shortrun = writeSuite("short_v1", "test_worlds: [1]\ntrain_worlds: [2]", 500);
  EXPECT_EQ(runCheck(good), 0);
  EXPECT_NE(runCheck(overlap), 0);
  EXPECT_NE(runCheck(shortrun), 0);
  // Across suites: world 101 is a test world of grounded_v1, so training on it is refused.
  const std::string leak = writeSuite("leak_v1", "test_worlds: [1]\ntrain_worlds: [101]", 2500);
  EXPECT_NE(runCheck(leak + " " EDENET_SOURCE_DIR "/config/suites/grounded_v1.yaml"), 0);
  for (const auto& p : {good, overlap, shortrun, leak}) removeSuite(p);
}

TEST(Suites, OnlyAQueryRunMayDriveTheOtherWay) {
  const std::string fields = "condition: sunny, lane_offset_m: 0.3, speed_mps: 8, gps: rtk, run_seed: 6, "
                             "start_m: 100, length_m: 2500, reverse: true}";
  const std::string query = writeSuite("back_v1", "test_worlds: [1]\ntrain_worlds: [2]", 2500,
                                       "{name: back, role: query, " + fields);
  const std::string map = writeSuite("backmap_v1", "test_worlds: [1]\ntrain_worlds: [2]", 2500, "", ", reverse: true");
  const std::string typo = writeSuite("typo_v1", "test_worlds: [1]\ntrain_worlds: [2]", 2500,
                                      "{name: back, role: query, reversed: true, " + fields);
  EXPECT_EQ(runCheck(query), 0);
  EXPECT_NE(runCheck(map), 0);   // the map run reversed
  EXPECT_NE(runCheck(typo), 0);  // an unknown key is named, not ignored
  for (const auto& p : {query, map, typo}) removeSuite(p);
}
