#include "common/config/config.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace terrlab::config {
namespace {

// Line numbers matter: the tests check them.
const char* const kScenario = R"(name: monterey
seed: 42
duration_s: 900
vehicle:
  model: remus100
  start: {lat_deg: 36.8, lon_deg: -121.9, depth_m: 50}
sensors:
  - name: dvl
    rate_hz: 5
  - name: mb
    rate_hz: 1
    beams: [1, 2, 3]
ins:
  aiding: [pmf]
)";

/// The message of the Error thrown by `f`, or "" when none is thrown.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Document scenario() { return Document::from_string(kScenario, "scenario.yaml"); }

// ---- a multi-level scenario struct, read in one place ----

struct Start {
  double lat_deg = 0, lon_deg = 0, depth_m = 10, heading_deg = 0;
};
struct Vehicle {
  std::string model = "remus100";
  double mass_kg = 30.5;
  Start start;
};
struct Sensor {
  std::string name;
  double rate_hz = 1;
  std::vector<int> beams;
};
struct Scenario {
  std::string name;
  std::uint64_t seed = 0;
  double duration_s = 0;
  double step_s = 0.1;
  Vehicle vehicle;
  std::vector<Sensor> sensors;
  std::vector<std::string> aiding;
};

Scenario read_scenario(Document& doc) {
  Scenario s;
  Section root = doc.root();
  root.require("name", s.name);
  root.get("seed", s.seed);
  root.require("duration_s", s.duration_s, Check::positive());
  root.get("step_s", s.step_s, Check::positive());
  Section veh = root.section("vehicle");
  veh.get("model", s.vehicle.model, Check::choices({"remus100", "hugin"}));
  veh.get("mass_kg", s.vehicle.mass_kg, Check::positive());
  Section start = veh.section("start");
  start.get("lat_deg", s.vehicle.start.lat_deg, Check::range(-90, 90));
  start.get("lon_deg", s.vehicle.start.lon_deg, Check::range(-180, 180));
  start.get("depth_m", s.vehicle.start.depth_m, Check::non_negative());
  start.get("heading_deg", s.vehicle.start.heading_deg);
  start.finish();
  veh.finish();
  for (Section sec : root.list("sensors")) {
    Sensor sensor;
    sec.require("name", sensor.name);
    sec.get("rate_hz", sensor.rate_hz, Check::positive());
    sec.get("beams", sensor.beams);
    sec.finish();
    s.sensors.push_back(sensor);
  }
  Section ins = root.section("ins");
  ins.get("aiding", s.aiding);
  ins.finish();
  root.finish();
  return s;
}

TEST(ConfigTest, ReadsMultiLevelStructEndToEnd) {
  Document doc = scenario();
  const Scenario s = read_scenario(doc);
  EXPECT_EQ(s.name, "monterey");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.duration_s, 900.0);
  EXPECT_EQ(s.step_s, 0.1);
  EXPECT_EQ(s.vehicle.model, "remus100");
  EXPECT_EQ(s.vehicle.mass_kg, 30.5);
  EXPECT_EQ(s.vehicle.start.lat_deg, 36.8);
  EXPECT_EQ(s.vehicle.start.lon_deg, -121.9);
  EXPECT_EQ(s.vehicle.start.depth_m, 50.0);
  ASSERT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.sensors[0].name, "dvl");
  EXPECT_EQ(s.sensors[0].rate_hz, 5.0);
  EXPECT_TRUE(s.sensors[0].beams.empty());
  EXPECT_EQ(s.sensors[1].beams, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.aiding, std::vector<std::string>{"pmf"});
  EXPECT_NO_THROW(doc.finish_all());
}

TEST(ConfigTest, ResolvedContainsDefaultsAndReadsBack) {
  Document doc = scenario();
  const Scenario s = read_scenario(doc);
  const YAML::Node r = doc.resolved();
  EXPECT_EQ(r["step_s"].as<double>(), 0.1);
  EXPECT_EQ(r["step_s"].Scalar(), "0.1");  // shortest round-trip text, not 0.10000000000000001
  EXPECT_EQ(r["vehicle"]["mass_kg"].as<double>(), 30.5);
  EXPECT_EQ(r["vehicle"]["start"]["heading_deg"].as<double>(), 0.0);
  EXPECT_EQ(r["sensors"][0]["beams"].size(), 0u);
  EXPECT_EQ(r["sensors"][1]["beams"][2].as<int>(), 3);
  EXPECT_EQ(r["sensors"][0]["name"].as<std::string>(), "dvl");
  EXPECT_EQ(r["seed"].as<std::uint64_t>(), 42u);

  // The resolved document reads back into the same struct with nothing unknown.
  YAML::Emitter out;
  out << r;
  Document again = Document::from_string(out.c_str(), "resolved.yaml");
  const Scenario t = read_scenario(again);
  EXPECT_EQ(t.step_s, s.step_s);
  EXPECT_EQ(t.vehicle.mass_kg, s.vehicle.mass_kg);
  EXPECT_EQ(t.sensors[1].beams, s.sensors[1].beams);
  EXPECT_EQ(t.aiding, s.aiding);
}

TEST(ConfigTest, ResolvedTextQuotesStringsThatLookLikeOtherTypes) {
  Document doc = Document::from_string(
      "id: '007'\nword: 'true'\nempty: ''\nplain: dvl\nnum: 7\nflag: true\nneg: '-1.5'\n", "t.yaml");
  Section r = doc.root();
  std::string id, word, empty, plain, neg;
  int num = 0;
  bool flag = false;
  std::vector<std::string> tags{"1", "a"};
  r.get("id", id);
  r.get("word", word);
  r.get("empty", empty);
  r.get("plain", plain);
  r.get("num", num);
  r.get("flag", flag);
  r.get("neg", neg);
  r.get("tags", tags);
  r.node("plain");
  const std::string text = doc.resolved_text();
  EXPECT_EQ(text,
            "id: \"007\"\nword: \"true\"\nempty: \"\"\nplain: dvl\nnum: 7\nflag: true\n"
            "neg: \"-1.5\"\ntags: [\"1\", a]\n");
  // Read back by plain yaml-cpp, the types survive.
  const YAML::Node back = YAML::Load(text);
  EXPECT_EQ(back["id"].Tag(), "!");
  EXPECT_EQ(back["num"].as<int>(), 7);
}

TEST(ConfigTest, AbsentSectionStillRecordsItsDefaults) {
  Document doc = Document::from_string("a: 1\n", "x.yaml");
  Section root = doc.root();
  int a = 0;
  root.get("a", a);
  Section terrain = root.section("terrain");
  EXPECT_FALSE(root.has("terrain"));
  double spacing = 10;
  terrain.get("spacing_m", spacing);
  std::vector<Section> none = root.list("sensors");
  EXPECT_TRUE(none.empty());
  terrain.finish();
  root.finish();
  const YAML::Node r = doc.resolved();
  EXPECT_EQ(r["terrain"]["spacing_m"].as<double>(), 10.0);
  EXPECT_TRUE(r["sensors"].IsSequence());
  EXPECT_EQ(r["sensors"].size(), 0u);
}

TEST(ConfigTest, UnknownKeyNamesKeyAndLine) {
  Document doc = Document::from_string("name: x\nduraton_s: 5\nother: 1\n", "scenario.yaml");
  Section root = doc.root();
  std::string name;
  double duration = 1;
  root.get("name", name);
  root.get("duration_s", duration);
  EXPECT_EQ(error_of([&] { root.finish(); }),
            "scenario.yaml:2: key 'duraton_s': unknown key (did you mean 'duration_s'?)");
}

TEST(ConfigTest, UnknownKeyInNestedListElement) {
  Document doc = Document::from_string(kScenario, "scenario.yaml");
  auto sensors = doc.root().list("sensors");
  std::string name;
  double rate = 0;
  sensors[1].get("name", name);
  sensors[1].get("rate_hz", rate);
  EXPECT_EQ(error_of([&] { sensors[1].finish(); }),
            "scenario.yaml:12: key 'sensors.1.beams': unknown key");
}

TEST(ConfigTest, KeyAccessedTwiceAndCopiesShareState) {
  Document doc = Document::from_string("a: 1\nb: {c: 2}\n", "x.yaml");
  Section root = doc.root();
  int a = 0;
  root.get("a", a);
  root.get("a", a);
  Section copy = root;
  int c = 0;
  copy.section("b").get("c", c);
  EXPECT_EQ(c, 2);
  EXPECT_NO_THROW(root.finish());               // "b" asked for through the copy
  EXPECT_NO_THROW(doc.root().finish());         // a new root Section sees the same record
  EXPECT_NO_THROW(doc.root().section("b").finish());
}

TEST(ConfigTest, FinishAllFindsUnknownKeysInSectionsHandedOut) {
  Document doc = Document::from_string("a: {b: 1, typo: 2}\n", "x.yaml");
  int b = 0;
  doc.root().section("a").get("b", b);
  EXPECT_EQ(error_of([&] { doc.finish_all(); }), "x.yaml:1: key 'a.typo': unknown key");
}

TEST(ConfigTest, WrongTypeMessages) {
  Document doc = Document::from_string(
      "n: abc\ni: 2.5\nb: yes\ns: [1]\nm: {x: 1}\ne:\nf: 1e3\nu: -1\nbig: 99999999999\n"
      "l: 5\nv: [1, x]\nnan: .nan\nhuge: 1e999\ninf: .inf\n",
      "t.yaml");
  Section r = doc.root();
  double d = 0;
  int i = 0;
  bool b = false;
  std::string s;
  std::uint64_t u = 0;
  std::vector<double> v;
  EXPECT_EQ(error_of([&] { r.get("n", d); }), "t.yaml:1: key 'n': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { r.get("i", i); }), "t.yaml:2: key 'i': expected an integer, got '2.5'");
  EXPECT_EQ(error_of([&] { r.get("b", b); }),
            "t.yaml:3: key 'b': expected true or false, got 'yes'");
  EXPECT_EQ(error_of([&] { r.get("s", s); }), "t.yaml:4: key 's': expected a string, got a list");
  EXPECT_EQ(error_of([&] { r.get("m", d); }), "t.yaml:5: key 'm': expected a number, got a map");
  EXPECT_EQ(error_of([&] { r.get("e", d); }),
            "t.yaml:6: key 'e': expected a number, got an empty value");
  EXPECT_EQ(error_of([&] { r.get("u", u); }),
            "t.yaml:8: key 'u': expected a non-negative integer, got '-1'");
  EXPECT_EQ(error_of([&] { r.get("big", i); }),
            "t.yaml:9: key 'big': expected an integer in [-2147483648, 2147483647], got "
            "'99999999999'");
  EXPECT_EQ(error_of([&] { r.get("l", v); }),
            "t.yaml:10: key 'l': expected a list of numbers, got '5'");
  EXPECT_EQ(error_of([&] { r.get("v", v); }),
            "t.yaml:11: key 'v.1': expected a number, got 'x'");
  EXPECT_EQ(error_of([&] { r.get("nan", d); }),
            "t.yaml:12: key 'nan': expected a number, got '.nan' (NaN)");
  EXPECT_EQ(error_of([&] { r.get("huge", d); }),
            "t.yaml:13: key 'huge': expected a number, got '1e999' (out of range)");
  r.get("f", d);
  EXPECT_EQ(d, 1000.0);  // YAML "1e3" is a double
  EXPECT_EQ(error_of([&] { r.get("f", i); }), "t.yaml:7: key 'f': expected an integer, got '1e3'");
  r.get("inf", d);
  EXPECT_EQ(d, HUGE_VAL);
  std::int64_t big = 0;
  r.get("big", big);
  EXPECT_EQ(big, 99999999999);
}

TEST(ConfigTest, ScalarsParse) {
  Document doc = Document::from_string(
      "b1: true\nb2: False\ni: -7\nj: +3\nu: 18446744073709551615\nd: -2.5e-3\ns: hello world\n"
      "q: '5'\nvs: [a, 'b c']\nvd: [1, 2.5, -3e2]\n",
      "t.yaml");
  Section r = doc.root();
  bool b1 = false, b2 = true;
  int i = 0, j = 0;
  std::uint64_t u = 0;
  double d = 0;
  std::string s, q;
  std::vector<std::string> vs;
  std::vector<double> vd;
  r.get("b1", b1);
  r.get("b2", b2);
  r.get("i", i);
  r.get("j", j);
  r.get("u", u);
  r.get("d", d);
  r.get("s", s);
  r.get("q", q);
  r.get("vs", vs);
  r.get("vd", vd);
  EXPECT_TRUE(b1);
  EXPECT_FALSE(b2);
  EXPECT_EQ(i, -7);
  EXPECT_EQ(j, 3);
  EXPECT_EQ(u, UINT64_MAX);
  EXPECT_EQ(d, -2.5e-3);
  EXPECT_EQ(s, "hello world");
  EXPECT_EQ(q, "5");
  EXPECT_EQ(vs, (std::vector<std::string>{"a", "b c"}));
  EXPECT_EQ(vd, (std::vector<double>{1, 2.5, -300}));
  EXPECT_NO_THROW(r.finish());
}

TEST(ConfigTest, OutOfRangeMessages) {
  Document doc = Document::from_string(
      "rate_hz: -1\nfrac: 2\nk: 0\nmodel: foo\nlist: [0.5, 1.5]\nnames: [a, z]\n", "t.yaml");
  Section r = doc.root();
  double d = 0;
  int k = 0;
  std::string s;
  std::vector<double> v;
  std::vector<std::string> names;
  EXPECT_EQ(error_of([&] { r.get("rate_hz", d, Check::positive()); }),
            "t.yaml:1: key 'rate_hz': must be > 0, got -1");
  EXPECT_EQ(error_of([&] { r.get("rate_hz", d, Check::non_negative()); }),
            "t.yaml:1: key 'rate_hz': must be >= 0, got -1");
  EXPECT_EQ(error_of([&] { r.get("frac", d, Check::range(0, 1)); }),
            "t.yaml:2: key 'frac': must be in [0, 1], got 2");
  Check open = Check::range(0, 1);
  open.min_exclusive = true;
  open.max_exclusive = true;
  EXPECT_EQ(error_of([&] { r.get("k", k, open); }), "t.yaml:3: key 'k': must be in (0, 1), got 0");
  Check at_most;
  at_most.max = -0.5;
  EXPECT_EQ(error_of([&] { r.get("k", d, at_most); }), "t.yaml:3: key 'k': must be <= -0.5, got 0");
  EXPECT_EQ(error_of([&] { r.get("model", s, Check::choices({"remus100", "hugin"})); }),
            "t.yaml:4: key 'model': must be one of [remus100, hugin], got 'foo'");
  EXPECT_EQ(error_of([&] { r.get("list", v, Check::range(0, 1)); }),
            "t.yaml:5: key 'list.1': must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of([&] { r.get("names", names, Check::choices({"a", "b"})); }),
            "t.yaml:6: key 'names.1': must be one of [a, b], got 'z'");
  EXPECT_NO_THROW(r.get("k", k, Check::range(0, 1)));  // bounds are inclusive by default
  EXPECT_THROW(r.get("model", d, Check::choices({"x"})), std::logic_error);  // misuse, not input
}

TEST(ConfigTest, MissingRequiredKey) {
  Document doc = scenario();
  Section root = doc.root();
  double mass = 0;
  double x = 0;
  EXPECT_EQ(error_of([&] { root.section("vehicle").require("mass_kg", mass); }),
            "scenario.yaml:4: key 'vehicle.mass_kg': missing required key");
  EXPECT_EQ(error_of([&] { root.require("step_s", x); }),
            "scenario.yaml:1: key 'step_s': missing required key");
  // Inside an absent section: the nearest present ancestor's line.
  EXPECT_EQ(error_of([&] { root.section("vehicle").section("guidance").require("altitude_m", x); }),
            "scenario.yaml:4: key 'vehicle.guidance.altitude_m': missing required key");
  EXPECT_EQ(error_of([&] { root.list("sensors")[1].require("type", x); }),
            "scenario.yaml:10: key 'sensors.1.type': missing required key");
}

TEST(ConfigTest, StructureErrors) {
  Document doc = Document::from_string("a: 5\nb: [1, 2]\nc: [{x: 1}, 3]\nd:\n", "t.yaml");
  Section r = doc.root();
  EXPECT_EQ(error_of([&] { r.section("a"); }), "t.yaml:1: key 'a': expected a map, got '5'");
  EXPECT_EQ(error_of([&] { r.section("b"); }), "t.yaml:2: key 'b': expected a map, got a list");
  EXPECT_EQ(error_of([&] { r.list("a"); }), "t.yaml:1: key 'a': expected a list of maps, got '5'");
  EXPECT_EQ(error_of([&] { r.list("c"); }), "t.yaml:3: key 'c.1': expected a map, got '3'");
  EXPECT_TRUE(r.list("d").empty());  // null is an empty list
  EXPECT_FALSE(r.section("d").has("x"));  // and an empty section
}

TEST(ConfigTest, LoadErrors) {
  EXPECT_EQ(error_of([] { Document::from_string("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); })
                .rfind("bad.yaml:", 0),
            0u);
  const std::string syntax = error_of([] { Document::from_string("a: 1\n  b: 2\n", "bad.yaml"); });
  EXPECT_EQ(syntax.rfind("bad.yaml:2: YAML syntax error: ", 0), 0u) << syntax;
  EXPECT_EQ(error_of([] { Document::from_string("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml:1: expected a map at the top level, got a list");
  EXPECT_EQ(error_of([] { Document::from_string("a: 1\nb:\n  c: 1\n  c: 2\n", "dup.yaml"); }),
            "dup.yaml:4: key 'b.c': duplicate key (first at line 3)");
  EXPECT_EQ(error_of([] { Document::from_file("/nonexistent/dir/s.yaml"); }),
            "/nonexistent/dir/s.yaml: cannot read file: no such file");
  EXPECT_NO_THROW(Document::from_string("", "empty.yaml").root().finish());
}

TEST(ConfigTest, FromFileReportsFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("terrlab_config_test_" + std::to_string(::testing::UnitTest::GetInstance()
                                                                 ->random_seed()) +
                     ".yaml");
  {
    std::ofstream out(path);
    out << "a: 1\nb:\n  c: nope\n";
  }
  Document doc = Document::from_file(path);
  double c = 0;
  EXPECT_EQ(error_of([&] { doc.root().section("b").get("c", c); }),
            path.string() + ":3: key 'b.c': expected a number, got 'nope'");
  std::filesystem::remove(path);
}

TEST(ConfigTest, SetOverridesNestedListsAndMaps) {
  Document doc = scenario();
  doc.set("sensors.1.beams.0=7");
  doc.set("sensors.0.rate_hz=2");
  doc.set("vehicle.start={lat_deg: 1.5, lon_deg: 2}");
  doc.set("ins.aiding=[]");
  doc.set("duration_s=1e3");
  doc.set("vehicle.mass_kg=40");  // creates a missing key
  const Scenario s = read_scenario(doc);
  EXPECT_EQ(s.sensors[1].beams, (std::vector<int>{7, 2, 3}));
  EXPECT_EQ(s.sensors[0].rate_hz, 2.0);
  EXPECT_EQ(s.vehicle.start.lat_deg, 1.5);
  EXPECT_EQ(s.vehicle.start.lon_deg, 2.0);
  EXPECT_EQ(s.vehicle.start.depth_m, 10.0);  // the whole map was replaced: default again
  EXPECT_TRUE(s.aiding.empty());
  EXPECT_EQ(s.duration_s, 1000.0);
  EXPECT_EQ(s.vehicle.mass_kg, 40.0);
  EXPECT_EQ(doc.resolved()["ins"]["aiding"].size(), 0u);
}

TEST(ConfigTest, SetReplacesWholeListAndCreatesNestedMaps) {
  Document doc = scenario();
  doc.set("sensors=[{name: alt, rate_hz: 10}]");
  doc.set("terrain.dtm.spacing_m=5");
  Section root = doc.root();
  auto sensors = root.list("sensors");
  ASSERT_EQ(sensors.size(), 1u);
  std::string name;
  sensors[0].get("name", name);
  EXPECT_EQ(name, "alt");
  double spacing = 10;
  root.section("terrain").section("dtm").get("spacing_m", spacing);
  EXPECT_EQ(spacing, 5.0);
  EXPECT_EQ(root.where("terrain"), "--set terrain.dtm.spacing_m=5");
  EXPECT_EQ(root.where("sensors"), "--set sensors=[{name: alt, rate_hz: 10}]");
  EXPECT_EQ(sensors[0].where("rate_hz"), "--set sensors=[{name: alt, rate_hz: 10}]");
  EXPECT_EQ(root.where("vehicle"), "scenario.yaml:4");
}

TEST(ConfigTest, ErrorsInOverriddenValuesNameTheCommandLine) {
  Document doc = scenario();
  doc.set("sensors.0.rate_hz=abc");
  doc.set("vehicle.colour=red");
  doc.set("sensors.1.rate_hz=-2");
  Section root = doc.root();
  auto sensors = root.list("sensors");
  double rate = 0;
  EXPECT_EQ(error_of([&] { sensors[0].get("rate_hz", rate); }),
            "--set sensors.0.rate_hz=abc: key 'sensors.0.rate_hz': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { sensors[1].get("rate_hz", rate, Check::positive()); }),
            "--set sensors.1.rate_hz=-2: key 'sensors.1.rate_hz': must be > 0, got -2");
  Section veh = root.section("vehicle");
  std::string model;
  veh.get("model", model);
  YAML::Node start = veh.node("start");
  EXPECT_EQ(start["lat_deg"].as<double>(), 36.8);
  EXPECT_EQ(error_of([&] { veh.finish(); }),
            "--set vehicle.colour=red: key 'vehicle.colour': unknown key");
  // Unchanged neighbours keep their file lines.
  EXPECT_EQ(sensors[0].where("name"), "scenario.yaml:8");
  EXPECT_EQ(sensors[1].where(), "scenario.yaml:10");
}

TEST(ConfigTest, BadSetPaths) {
  Document doc = scenario();
  EXPECT_EQ(error_of([&] { doc.set("sensors.5.rate_hz=2"); }),
            "--set sensors.5.rate_hz=2: key 'sensors.5': index 5 past the end of the list "
            "(2 elements)");
  EXPECT_EQ(error_of([&] { doc.set("sensors.2=x"); }),
            "--set sensors.2=x: key 'sensors.2': index 2 past the end of the list (2 elements)");
  EXPECT_EQ(error_of([&] { doc.set("sensors.dvl.rate_hz=2"); }),
            "--set sensors.dvl.rate_hz=2: key 'sensors.dvl': expected a list index (the value at "
            "'sensors' is a list), got 'dvl'");
  EXPECT_EQ(error_of([&] { doc.set("seed.x=1"); }),
            "--set seed.x=1: key 'seed': expected a map or a list to set 'x' in, got '42'");
  EXPECT_EQ(error_of([&] { doc.set("seed"); }), "--set seed: expected key.path=value");
  EXPECT_EQ(error_of([&] { doc.set("=3"); }), "--set =3: expected key.path=value");
  EXPECT_EQ(error_of([&] { doc.set("a..b=1"); }), "--set a..b=1: key 'a..b': empty key in the path");
  EXPECT_EQ(error_of([&] { doc.set("seed=[1, 2"); }).rfind(
                "--set seed=[1, 2: key 'seed': value is not valid YAML: ", 0),
            0u);
  // A failed set leaves the document unchanged.
  std::uint64_t seed = 0;
  doc.root().get("seed", seed);
  EXPECT_EQ(seed, 42u);
}

TEST(ConfigTest, SetValueKeepsEqualsSignsAndLaterSetWins) {
  Document doc = scenario();
  doc.set("name=a=b");
  doc.set("seed=1");
  doc.set("seed=7");
  std::string name;
  std::uint64_t seed = 0;
  Section root = doc.root();
  root.get("name", name);
  root.get("seed", seed);
  EXPECT_EQ(name, "a=b");
  EXPECT_EQ(seed, 7u);
  EXPECT_EQ(root.where("seed"), "--set seed=7");
}

TEST(ConfigTest, NodePassthroughIsRecordedAsIs) {
  Document doc = Document::from_string("synthetic: {kind: hills, amplitude_m: 12}\n", "t.yaml");
  Section r = doc.root();
  YAML::Node n = r.node("synthetic");
  EXPECT_EQ(n["kind"].as<std::string>(), "hills");
  EXPECT_TRUE(r.node("absent").IsNull());
  EXPECT_NO_THROW(r.finish());
  n["kind"] = "changed";  // a copy: the document and the record are untouched
  EXPECT_EQ(doc.resolved()["synthetic"]["kind"].as<std::string>(), "hills");
  EXPECT_EQ(doc.raw()["synthetic"]["amplitude_m"].as<int>(), 12);
}

TEST(ConfigTest, PathAndWhere) {
  Document doc = scenario();
  Section root = doc.root();
  auto sensors = root.list("sensors");
  EXPECT_EQ(root.path(), "");
  EXPECT_EQ(sensors[1].path(), "sensors.1");
  EXPECT_EQ(root.section("vehicle").section("start").path(), "vehicle.start");
  EXPECT_EQ(sensors[1].where("beams"), "scenario.yaml:12");
  EXPECT_EQ(root.where("ins"), "scenario.yaml:13");
  EXPECT_EQ(error_of([&] { sensors[0].fail("rate_hz", "too fast for this sensor"); }),
            "scenario.yaml:9: key 'sensors.0.rate_hz': too fast for this sensor");
}

}  // namespace
}  // namespace terrlab::config
