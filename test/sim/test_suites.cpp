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

std::string writeSuite(const std::string& name, const std::string& worlds_line, double length) {
  char dir[] = "/tmp/edenet_suite_XXXXXX";
  const std::string path = std::string(mkdtemp(dir)) + "/" + name + ".yaml";
  std::ofstream f(path);
  f << "suite: " << name << "\nversion: 1\nsensor: grounded\nroute_length_m: 6000\n" << worlds_line << "\nruns:\n";
  const char* runs[][3] = {{"m", "map", "sunny"}, {"a", "query", "sunny"}, {"b", "query", "rainy"}, {"c", "query", "snowy"}};
  for (auto& r : runs)
    f << "  - {name: " << r[0] << ", role: " << r[1] << ", condition: " << r[2] << ", lane_offset_m: "
      << (r[0][0] == 'a' ? 3.5 : 0.0) << ", speed_mps: 8, gps: rtk, run_seed: 1, start_m: 100, length_m: " << length << "}\n";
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
