/// A node's --config file (common/node/node_file.h): the run-wide scenario keys, one rule for relative
/// paths (scenario.dir, else the file's folder), unknown keys refused naming file and line.
#include "common/node/node_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace terrlab::node {
namespace {

namespace fs = std::filesystem;

class NodeFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("terrlab_node_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    const fs::path f = dir_ / "node.yaml";
    std::ofstream(f) << text;
    return f;
  }
  fs::path dir_;
};

TEST_F(NodeFileTest, ReadsTheScenarioKeys) {
  NodeFile file(write("scenario: {name: s, seed: 7, duration_s: 12.5, step_s: 0.05}\n"));
  EXPECT_EQ(file.scenario().name, "s");
  EXPECT_EQ(file.scenario().seed, 7U);
  EXPECT_EQ(file.scenario().duration_s, 12.5);
  EXPECT_EQ(file.scenario().step_s, 0.05);
  EXPECT_TRUE(file.scenario().dir.empty());
  EXPECT_NO_THROW(file.finish());
}

TEST_F(NodeFileTest, RelativePathsAreAgainstScenarioDirElseTheFilesFolder) {
  {
    NodeFile file(write("scenario: {seed: 1}\n"));
    EXPECT_EQ(file.base_dir(), dir_);
    EXPECT_EQ(file.resolve("data/a.csv"), dir_ / "data/a.csv");
    EXPECT_EQ(file.resolve("/abs/a.csv"), fs::path("/abs/a.csv"));
    EXPECT_EQ(file.resolve(""), fs::path());
  }
  NodeFile file(write("scenario: {seed: 1, dir: /srv/scenarios}\n"));
  EXPECT_EQ(file.base_dir(), fs::path("/srv/scenarios"));
  EXPECT_EQ(file.resolve("data/a.csv"), fs::path("/srv/scenarios/data/a.csv"));
}

TEST_F(NodeFileTest, UnknownKeysAreErrorsNamingFileAndLine) {
  try {
    NodeFile file(write("scenario:\n  seed: 1\n  sed: 2\n"));
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("node.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.sed"), std::string::npos) << e.what();
  }
  NodeFile file(write("scenario: {seed: 1}\nins: {model: bias}\n"));
  try {
    file.finish();
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'ins'"), std::string::npos) << e.what();
  }
  NodeFile shared(write("scenario: {seed: 1}\nins: {model: bias}\n"));
  shared.ignore_other_sections();
  EXPECT_NO_THROW(shared.finish());
}

TEST_F(NodeFileTest, BadValuesAreErrors) {
  EXPECT_THROW(NodeFile(write("scenario: {step_s: 0}\n")), config::Error);
  EXPECT_THROW(NodeFile(write("scenario: {seed: many}\n")), config::Error);
  EXPECT_THROW(NodeFile(dir_ / "missing.yaml"), config::Error);
}

}  // namespace
}  // namespace terrlab::node
