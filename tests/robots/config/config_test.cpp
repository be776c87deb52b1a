#include "robots/config/config.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using adultsim::test::ScratchDir;

namespace {

struct Inner {
  double gain = 1.0;
  int count = 3;
  template <class V>
  void visit(V& v) {
    v("gain", gain, {0.0, 10.0});
    v("count", count, {0, 100});
  }
};

struct Outer {
  std::string mode = "fast";
  bool enabled = true;
  Inner inner;
  std::vector<Inner> list;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  template <class V>
  void visit(V& v) {
    v("mode", mode, config::Choices{{"fast", "slow"}});
    v("enabled", enabled);
    v("inner", inner);
    v("list", list);
    v("offset_m", offset_m, {-1.0, 1.0});
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

config::Layers layers_from(const std::string& yaml, const std::string& origin = "test.yaml") {
  config::Layers layers;
  layers.merge(YAML::Load(yaml), origin);
  return layers;
}

TEST(Config, ReadsValuesAndKeepsDefaults) {
  const auto o = config::read<Outer>(layers_from("inner: {gain: 2.5}\nlist: [{count: 7}]\noffset_m: [0.1, 0.2, 0.3]"), "");
  EXPECT_EQ(o.mode, "fast");
  EXPECT_DOUBLE_EQ(o.inner.gain, 2.5);
  EXPECT_EQ(o.inner.count, 3);
  ASSERT_EQ(o.list.size(), 1u);
  EXPECT_EQ(o.list[0].count, 7);
  EXPECT_DOUBLE_EQ(o.offset_m.z(), 0.3);
}

TEST(Config, UnknownKeyNamesFileLineAndPath) {
  const std::string msg = error_of([] { config::read<Outer>(layers_from("inner:\n  gian: 2.5\n", "m.yaml"), ""); });
  EXPECT_NE(msg.find("m.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inner.gian"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gain"), std::string::npos) << "lists the known keys: " << msg;
}

TEST(Config, WrongTypeAndRangeAreErrors) {
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("inner: {gain: abc}"), ""); }).find("expected a number"),
            std::string::npos);
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("inner: {count: 2.5}"), ""); }).find("expected an integer"),
            std::string::npos);
  const std::string range = error_of([] { config::read<Outer>(layers_from("inner: {gain: 11}"), ""); });
  EXPECT_NE(range.find("inner.gain"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 10]"), std::string::npos) << range;
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("mode: medium"), ""); }).find("not one of"),
            std::string::npos);
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("enabled: maybe"), ""); }).find("true or false"),
            std::string::npos);
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("offset_m: [0, 0]"), ""); }).find("list of 3"),
            std::string::npos);
  EXPECT_NE(error_of([] { config::read<Outer>(layers_from("inner: {gain: nan}"), ""); }).find("finite"),
            std::string::npos);
  // a negative integer is read as one, then checked against the range
  const std::string negative = error_of([] { config::read<Outer>(layers_from("inner: {count: -1}"), ""); });
  EXPECT_NE(negative.find("[0, 100]"), std::string::npos) << negative;
}

TEST(Config, LaterLayersWinAndSetOverrides) {
  config::Layers layers = layers_from("inner: {gain: 2.0, count: 5}");
  layers.merge(YAML::Load("inner: {gain: 3.0}"), "team.yaml");
  layers.set("inner.count=9");
  const auto o = config::read<Outer>(layers, "");
  EXPECT_DOUBLE_EQ(o.inner.gain, 3.0);
  EXPECT_EQ(o.inner.count, 9);
}

TEST(Config, SetIntoListElement) {
  config::Layers layers = layers_from("list: [{gain: 1}, {gain: 2}]");
  layers.set("list[1].gain=4.5");
  EXPECT_DOUBLE_EQ(config::read<Outer>(layers, "").list[1].gain, 4.5);
  EXPECT_NE(error_of([&] { layers.set("list[5].gain=1"); }).find("no list element"), std::string::npos);
}

TEST(Config, UnknownSetKeyNamesTheAssignment) {
  config::Layers layers = layers_from("inner: {gain: 2.0}");
  layers.set("inner.gainn=3");
  const std::string msg = error_of([&] { config::read<Outer>(layers, ""); });
  EXPECT_NE(msg.find("--set inner.gainn=3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(Config, MalformedAssignmentsAreErrors) {
  config::Layers layers;
  EXPECT_NE(error_of([&] { layers.set("novalue"); }).find("key.path=value"), std::string::npos);
  EXPECT_NE(error_of([&] { layers.set("a..b=1"); }).find("malformed key path"), std::string::npos);
  EXPECT_NE(error_of([&] { layers.set("a[x]=1"); }).find("index must be a number"), std::string::npos);
}

TEST(Config, MissingAndMalformedFilesNameTheFile) {
  const ScratchDir dir;
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << "a: [1, 2\nb: 3\n";
  config::Layers layers;
  const std::string malformed = error_of([&] { layers.merge_file(bad); });
  EXPECT_NE(malformed.find("bad.yaml"), std::string::npos) << malformed;
  EXPECT_NE(malformed.find("malformed YAML"), std::string::npos) << malformed;
  const std::string missing = error_of([&] { layers.merge_file(dir / "missing.yaml"); });
  EXPECT_NE(missing.find("missing.yaml: cannot open"), std::string::npos) << missing;
}

TEST(Config, WriterRoundTrips) {
  Outer o;
  o.inner.gain = 4.25;
  o.list.push_back(Inner{0.5, 2});
  o.mode = "slow";
  const YAML::Node node = config::to_yaml(o);
  config::Layers layers;
  layers.merge(YAML::Load(YAML::Dump(node)), "written");
  const auto back = config::read<Outer>(layers, "");
  EXPECT_EQ(back.mode, "slow");
  EXPECT_DOUBLE_EQ(back.inner.gain, 4.25);
  ASSERT_EQ(back.list.size(), 1u);
  EXPECT_EQ(back.list[0].count, 2);
}

}  // namespace
