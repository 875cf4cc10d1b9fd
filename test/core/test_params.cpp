// Config files through FlatYaml and ParamReader: the shipped yaml loads, and every kind
// of mistake is named with its file, line or key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/localize/localizer_config.hpp"

using edenet::ConfigError;
using edenet::FlatYaml;
using edenet::ParamReader;

namespace {

std::string parseError(const std::string& text) {
  try {
    FlatYaml::parse(text, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string readError(const std::string& text) {
  try {
    const FlatYaml y = FlatYaml::parse(text, "test.yaml");
    ParamReader p(y);
    edenet::readPreprocessConfig(p);
    edenet::readWindowConfig(p);
    p.rejectUnknownKeys();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FlatYaml, ShippedLocalizerConfigLoads) {
  const FlatYaml y = FlatYaml::load(std::string(EDENET_SOURCE_DIR) + "/config/localizer.yaml");
  ParamReader p(y);
  const edenet::LocalizerConfig c = edenet::readLocalizerConfig(p);
  p.rejectUnknownKeys();  // offline tools validate the whole file too
  const edenet::PreprocessConfig& pre = c.preprocess;
  const edenet::WindowConfig& win = c.window;
  EXPECT_DOUBLE_EQ(c.expected_rate_hz, 126.0);
  EXPECT_EQ(pre.time_zero_mode, edenet::TimeZeroMode::kFirstBreakCommon);
  EXPECT_DOUBLE_EQ(pre.dewow_window_ns, 5.0);
  EXPECT_DOUBLE_EQ(pre.crop_end_ns, 32.0);
  EXPECT_EQ(pre.depth_bins, 64);
  EXPECT_TRUE(pre.remove_dc);
  EXPECT_EQ(win.length, 100);
}

// The struct initialisers are the defaults of every reader (a key missing from a user's
// file or the parameter server takes them); the shipped yaml documents them. Each key of
// the yaml must hold exactly its struct default, and every key a reader knows must be in
// the yaml, so the two are one source.
TEST(ParamReader, TheShippedYamlHoldsEveryKeyWithItsStructDefault) {
  const FlatYaml y = FlatYaml::load(std::string(EDENET_SOURCE_DIR) + "/config/localizer.yaml");
  ParamReader p(y);
  edenet::readLocalizerConfig(p);
  ASSERT_GT(p.defaults().size(), 50u);
  for (const auto& [key, def] : p.defaults()) {
    ASSERT_TRUE(y.has(key)) << key << " is read but not documented in config/localizer.yaml";
    if (def.is_text) {
      std::string value;
      ASSERT_TRUE(y.getString(key, &value)) << key;
      EXPECT_EQ(value, def.text) << key << ": the yaml says '" << value << "', the struct default '" << def.text << "'";
    } else {
      double value = 0.0;
      bool flag = false;
      if (y.getBool(key, &flag)) value = flag ? 1.0 : 0.0;
      else ASSERT_TRUE(y.getDouble(key, &value)) << key;
      EXPECT_DOUBLE_EQ(value, def.number) << key << ": the yaml says " << value << ", the struct default " << def.number;
    }
  }
  for (const std::string& key : y.keys()) EXPECT_TRUE(p.defaults().count(key)) << key << " is in the yaml but read by no one";
}

TEST(FlatYaml, ParsesScalarsCommentsAndQuotes) {
  const FlatYaml y = FlatYaml::parse("a: 3   # three\nb: 2.5e-1\nc: true\nd: 'x # not a comment'\n\n# only\ne: word\n",
                                     "t");
  int a = 0;
  double b = 0;
  bool c = false;
  std::string d, e;
  EXPECT_TRUE(y.getInt("a", &a));
  EXPECT_EQ(a, 3);
  EXPECT_TRUE(y.getDouble("a", &b));  // integers are numbers too
  EXPECT_TRUE(y.getDouble("b", &b));
  EXPECT_DOUBLE_EQ(b, 0.25);
  EXPECT_FALSE(y.getInt("b", &a));
  EXPECT_TRUE(y.getBool("c", &c));
  EXPECT_TRUE(c);
  EXPECT_TRUE(y.getString("d", &d));
  EXPECT_EQ(d, "x # not a comment");
  EXPECT_FALSE(y.getDouble("d", &b));
  EXPECT_TRUE(y.getString("e", &e));
  EXPECT_EQ(y.keys().size(), 5u);
}

TEST(FlatYaml, RejectsWhatItCannotRepresentNamingTheLine) {
  EXPECT_NE(parseError("a: 1\n  b: 2\n").find("test.yaml:2: illegal map value: 'b: 2'"), std::string::npos)
      << parseError("a: 1\n  b: 2\n");
  EXPECT_NE(parseError("a:\n  b: 2\n").find("test.yaml:1: key 'a': lists and maps are not supported"),
            std::string::npos);
  EXPECT_NE(parseError("a: 1\na: 2\n").find("test.yaml:2: duplicate key 'a'"), std::string::npos);
  EXPECT_NE(parseError("a: 'open\n").find("unterminated quote"), std::string::npos);
  EXPECT_NE(parseError("a: [1, 2]\n").find("lists and maps"), std::string::npos);
  EXPECT_NE(parseError("just words\n").find("expected 'key: value'"), std::string::npos);
  EXPECT_NE(parseError("a:\n").find("has no value"), std::string::npos);
  EXPECT_NE(parseError("b: 1\na: ~\n").find("test.yaml:2: key 'a' has no value"), std::string::npos);
  EXPECT_NE(parseError("a: 1\n---\nb: 2\n").find("test.yaml:2: more than one yaml document"), std::string::npos);
  // yaml-cpp's LoadAll never returned on these (a ',' it never consumes): refused instead.
  EXPECT_NE(parseError(",a\n").find("test.yaml:1:"), std::string::npos) << parseError(",a\n");
  EXPECT_NE(parseError("# c\n\"a\", b: 1\n").find("test.yaml:2:"), std::string::npos) << parseError("# c\n\"a\", b: 1\n");
  EXPECT_NE(parseError("on: 1\n").find("key 'on' is not a string to YAML 1.1"), std::string::npos);
  EXPECT_THROW(FlatYaml::load("/nonexistent/config.yaml"), ConfigError);
}

TEST(ParamReader, NamesWrongTypesBadValuesAndUnknownKeys) {
  EXPECT_NE(readError("depth_bins: 64.5\n").find("test.yaml/depth_bins must be an integer"), std::string::npos);
  EXPECT_NE(readError("remove_dc: 'yes'\n").find("remove_dc must be a boolean"), std::string::npos);
  EXPECT_NE(readError("depth_bins: 1\n").find("test.yaml/depth_bins = 1"), std::string::npos);
  EXPECT_NE(readError("time_zero_mode: sometimes\n").find("time_zero_mode = 'sometimes'"), std::string::npos);
  const std::string typo = readError("dewow_windw_ns: 3\n");
  EXPECT_NE(typo.find("unknown parameter(s) in test.yaml: dewow_windw_ns"), std::string::npos) << typo;
  EXPECT_EQ(readError("depth_bins: 32\nwindow_length: 50\n"), "");
  // A float for an integer is refused (roscpp alone would round it), a string for a number too.
  EXPECT_NE(readError("depth_bins: 64.0\n").find("depth_bins must be an integer"), std::string::npos);
  EXPECT_NE(readError("gain_max: '100'\n").find("gain_max must be a number"), std::string::npos);
}

TEST(ParamReader, ADepthShiftBeyondAQuarterOfTheCropIsNamed) {
  const auto error = [](const std::string& text) -> std::string {
    try {
      const FlatYaml y = FlatYaml::parse(text, "test.yaml");
      ParamReader p(y);
      edenet::readLocalizerConfig(p);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  // The default crop is 32 ns: shifts up to 8 ns; a 16 ns crop halves that.
  EXPECT_EQ(error("search_depth_shifts_ns: '0 -1 0.5'\n"), "");
  EXPECT_EQ(error("search_depth_shifts_ns: '8'\n"), "");
  const std::string far = error("crop_end_ns: 16.0\nsearch_depth_shifts_ns: '0 -5'\n");
  EXPECT_NE(far.find("test.yaml/search_depth_shifts_ns = '0 -5': -5 ns is beyond +-4 ns"), std::string::npos) << far;
  EXPECT_NE(error("search_depth_shifts_ns: '0 0'\n").find("0 ns is listed twice"), std::string::npos);
  // One shift may be written as a plain number (as `--set search_depth_shifts_ns=-1` gives it).
  const FlatYaml one = FlatYaml::parse("search_depth_shifts_ns: -1\n", "test.yaml");
  ParamReader p(one);
  EXPECT_EQ(edenet::readLocalizerConfig(p).search.depth_shifts_ns, std::vector<double>{-1.0});
  EXPECT_NE(error("search_depth_shifts_ns: true\n").find("must be a string of numbers"), std::string::npos);
  // Channel shifts: none by default; a list, or one plain number; the fault named with the key.
  EXPECT_TRUE(edenet::LocalizerConfig().search.channel_shifts.empty());
  const FlatYaml two = FlatYaml::parse("search_channel_shifts: '1 -1'\n", "test.yaml");
  ParamReader q(two);
  EXPECT_EQ(edenet::readLocalizerConfig(q).search.channel_shifts, (std::vector<int>{1, -1}));
  const std::string zero = error("search_channel_shifts: '0 1'\n");
  EXPECT_NE(zero.find("test.yaml/search_channel_shifts = '0 1': 0 is the window as it is"), std::string::npos) << zero;
  EXPECT_NE(error("search_channel_shifts: 2.5\n").find("'2.5' is not a whole number"), std::string::npos);
}

// What rosparam (PyYAML, YAML 1.1) reads as a string though it looks like a number is
// named as such, with the spelling that is a number.
TEST(ParamReader, AnExponentWithoutADotIsNamedAsAString) {
  const std::string e = readError("first_break_threshold: 1e-3\n");
  EXPECT_NE(e.find("first_break_threshold must be a number: '1e-3' is a string to YAML 1.1"), std::string::npos) << e;
  EXPECT_NE(e.find("1.0e-3"), std::string::npos) << e;
  EXPECT_EQ(readError("first_break_threshold: 1.0e-3\n"), "");
}

// The booleans of YAML 1.1, which rosparam gives the node: the offline reader takes them too.
TEST(FlatYaml, GpsPriorYesOnTrueAreTrueAsOnTheNode) {
  const std::string shipped = std::string(EDENET_SOURCE_DIR) + "/config/localizer.yaml";
  for (const char* word : {"yes", "Yes", "YES", "on", "On", "ON", "true", "True", "TRUE"}) {
    FlatYaml y = FlatYaml::load(shipped);
    y.overlay(FlatYaml::parse(std::string("gps_prior: ") + word + "\n", "overlay.yaml"));
    ParamReader p(y);
    EXPECT_TRUE(edenet::readLocalizerConfig(p).gps_prior.enabled) << word;
    p.rejectUnknownKeys();
  }
  for (const char* word : {"no", "No", "NO", "off", "Off", "OFF", "false", "False", "FALSE"}) {
    bool value = true;
    EXPECT_TRUE(FlatYaml::parse(std::string("gps_prior: ") + word + "\n", "t").getBool("gps_prior", &value)) << word;
    EXPECT_FALSE(value) << word;
  }
  // Not booleans to YAML 1.1: single letters (YAML 1.0) and quoted words are strings.
  EXPECT_NE(readError("remove_dc: y\n").find("remove_dc must be a boolean"), std::string::npos);
  EXPECT_NE(readError("remove_dc: \"on\"\n").find("remove_dc must be a boolean"), std::string::npos);
}

// Plain scalars typed as PyYAML's SafeLoader types them (values checked against PyYAML 6).
TEST(FlatYaml, NumbersAndStringsAsYaml11) {
  const FlatYaml y = FlatYaml::parse(
      "octal: 017\nhex: 0x1F\nbinary: -0b101\nunderscores: 1_000\nsexagesimal: 1:30\nzero: 0\n"
      "leading_dot: .5\ntrailing_dot: 5.\nexponent: 1.5e+3\nfloat_sexagesimal: 1:30.5\ninfinity: -.inf\n"
      "no_dot: 1e-3\nunsigned_exponent: 1.5e3\nsigned_dot: -.5\nnot_octal: 09\npython_octal: 0o17\n"
      "none_word: None\ndate: 2024-01-31\nquoted: '017'\ntagged: !!str 017\ntagged_float: !!float 3\n"
      "big: 3000000000\nlist_in_text: '[1, 2]'\nalias_source: &n 7\nalias: *n\n",
      "t");
  const std::pair<const char*, int> ints[] = {{"octal", 15},      {"hex", 31}, {"binary", -5}, {"underscores", 1000},
                                              {"sexagesimal", 90}, {"zero", 0}, {"alias", 7}};
  for (const auto& [key, expected] : ints) {
    int v = -1;
    EXPECT_TRUE(y.getInt(key, &v)) << key;
    EXPECT_EQ(v, expected) << key;
  }
  const std::pair<const char*, double> reals[] = {{"leading_dot", 0.5},        {"trailing_dot", 5.0},
                                                  {"exponent", 1500.0},        {"float_sexagesimal", 90.5},
                                                  {"infinity", -HUGE_VAL},     {"tagged_float", 3.0},
                                                  {"octal", 15.0}};
  for (const auto& [key, expected] : reals) {
    double v = 0;
    EXPECT_TRUE(y.getDouble(key, &v)) << key;
    EXPECT_EQ(v, expected) << key;
  }
  int i = 0;
  EXPECT_FALSE(y.getInt("leading_dot", &i));  // a float is no integer
  for (const char* key : {"no_dot", "unsigned_exponent", "signed_dot", "not_octal", "python_octal", "none_word",
                          "quoted", "tagged", "list_in_text"}) {
    std::string text;
    double v = 0;
    EXPECT_TRUE(y.getString(key, &text)) << key;
    EXPECT_FALSE(y.getDouble(key, &v)) << key;
  }
  std::string text;
  double v = 0;
  EXPECT_FALSE(y.getString("date", &text));  // a timestamp: no string, no number
  EXPECT_FALSE(y.getDouble("date", &v));
  EXPECT_FALSE(y.getDouble("big", &v));  // beyond XML-RPC's 32-bit integers: the server refuses it
  EXPECT_FALSE(y.getString("octal", &text));  // a number is no string (as on the parameter server)
}

// A malformed file names itself and the line, whatever the fault.
TEST(FlatYaml, AMalformedFileIsNamedWithItsLine) {
  const std::string path = testing::TempDir() + "/edenet_malformed.yaml";
  std::ofstream(path) << "depth_bins: 64\nwindow_length: [100\ngain_max: 100.0\n";
  try {
    FlatYaml::load(path);
    FAIL() << "malformed yaml accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("end of sequence flow not found"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_NE(parseError("a: 1\nb: {c\n").find("test.yaml:2: end of map flow not found: 'b: {c'"), std::string::npos)
      << parseError("a: 1\nb: {c\n");
  EXPECT_NE(parseError("a: 1\nb: x: y\n").find("test.yaml:2: illegal map value: 'b: x: y'"), std::string::npos)
      << parseError("a: 1\nb: x: y\n");
  EXPECT_NE(parseError("a: 1\n\tb: 2\n").find("test.yaml:2:"), std::string::npos);
}

TEST(FlatYaml, SetOverridesAValue) {
  FlatYaml y = FlatYaml::parse("depth_bins: 64\n", "t");
  y.set("depth_bins", "32");
  y.set("crop_end_ns", "20");
  ParamReader p(y);
  const edenet::PreprocessConfig pre = edenet::readPreprocessConfig(p);
  EXPECT_EQ(pre.depth_bins, 32);
  EXPECT_DOUBLE_EQ(pre.crop_end_ns, 20.0);
  EXPECT_THROW(y.set("bad key", "1"), ConfigError);
  // Typed as `rosparam set` types its value; an empty value is the empty string.
  bool on = false;
  std::string text = "x";
  y.set("gps_prior", "on");
  EXPECT_TRUE(y.getBool("gps_prior", &on) && on);
  y.set("map", "");
  EXPECT_TRUE(y.getString("map", &text));
  EXPECT_EQ(text, "");
  y.set("map", "'on'");
  EXPECT_TRUE(y.getString("map", &text));
  EXPECT_EQ(text, "on");
  EXPECT_THROW(y.set("map", "[1, 2]"), ConfigError);
}

TEST(FlatYaml, OverlayReplacesItsKeysOnlyAndNamesBothFiles) {
  FlatYaml y = FlatYaml::parse("depth_bins: 64\ncrop_end_ns: 32\n", "base.yaml");
  y.overlay(FlatYaml::parse("depth_bins: 32\nfilter_confidence_calibration: '0.1:0.2 0.9:0.8'\n", "cmu.yaml"));
  int bins = 0;
  double crop = 0;
  std::string knots;
  EXPECT_TRUE(y.getInt("depth_bins", &bins));
  EXPECT_EQ(bins, 32);
  EXPECT_TRUE(y.getDouble("crop_end_ns", &crop));  // untouched by the overlay
  EXPECT_DOUBLE_EQ(crop, 32.0);
  EXPECT_TRUE(y.getString("filter_confidence_calibration", &knots));  // quoting kept
  EXPECT_EQ(knots, "0.1:0.2 0.9:0.8");
  EXPECT_EQ(y.where(), "base.yaml + cmu.yaml");
}

TEST(FlatYaml, ShippedCmuOverlayAppliesToTheShippedConfig) {
  FlatYaml y = FlatYaml::load(std::string(EDENET_SOURCE_DIR) + "/config/localizer.yaml");
  const FlatYaml cmu = FlatYaml::load(std::string(EDENET_SOURCE_DIR) + "/config/localizer_cmu.yaml");
  // Only what the cmu model and sensor need differently (filter keys that scale with its
  // descriptor distances, the sensor's sweep rate, the depth shifts measured for the default
  // weights only): the preprocessing and window stay the shipped ones, since those weights
  // were trained on them.
  for (const std::string& key : cmu.keys()) {
    EXPECT_TRUE(y.has(key)) << key << " is not a localizer key";
    EXPECT_TRUE(key.rfind("filter_", 0) == 0 || key == "expected_rate_hz" || key == "search_depth_shifts_ns") << key;
  }
  y.overlay(cmu);
  ParamReader p(y);
  edenet::readLocalizerConfig(p);
  p.rejectUnknownKeys();
}

// Every shipped file in config/ is either the full configuration or an overlay of it, and
// each overlay applied over it gives a valid configuration (no stale or misspelt key).
TEST(FlatYaml, EveryShippedOverlayAppliesToTheShippedConfig) {
  const std::string dir = std::string(EDENET_SOURCE_DIR) + "/config";
  int overlays = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "localizer.yaml") continue;
    FlatYaml y = FlatYaml::load(dir + "/localizer.yaml");
    const FlatYaml overlay = FlatYaml::load(entry.path().string());
    for (const std::string& key : overlay.keys()) EXPECT_TRUE(y.has(key)) << entry.path() << ": " << key;
    y.overlay(overlay);
    ParamReader p(y);
    EXPECT_NO_THROW({
      edenet::readLocalizerConfig(p);
      p.rejectUnknownKeys();
    }) << entry.path();
    ++overlays;
  }
  EXPECT_GE(overlays, 3);  // localizer_cmu.yaml, localizer_real.yaml, localizer_grounded_v1.yaml
}

TEST(ParamReader, ABadConfidenceModelIsNamedAndAnEmptyOneSwitchesItOff) {
  const auto read = [](const std::string& text, edenet::LocalizerConfig* out) -> std::string {
    try {
      const FlatYaml y = FlatYaml::parse(text, "test.yaml");
      ParamReader p(y);
      *out = edenet::readLocalizerConfig(p);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  edenet::LocalizerConfig c;
  EXPECT_EQ(read("filter_confidence_model: ''\n", &c), "");
  EXPECT_TRUE(c.filter.confidence_model.empty());
  EXPECT_EQ(read("filter_confidence_model: '1 2 -3 4'\n", &c), "");
  EXPECT_EQ(c.filter.confidence_model, (std::vector<double>{1, 2, -3, 4}));
  const std::string three = read("filter_confidence_model: '1 2 3'\n", &c);
  EXPECT_NE(three.find("test.yaml/filter_confidence_model = '1 2 3': 3 coefficients, expected 5"), std::string::npos)
      << three;
}
