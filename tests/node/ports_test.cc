/// The typed ports of a node adapter (common/node/ports.h): inputs viewed per type (absent ones empty),
/// outputs collected per type in the order written.
#include "common/node/ports.h"

#include <gtest/gtest.h>

#include <string>

namespace terrlab::node {
namespace {

struct Ping {
  int stamp = 0;
};
struct Fix {
  std::string name;
};

TEST(NodePorts, InputsAreViewsPerTypeAndAbsentOnesAreEmpty) {
  const std::vector<Ping> pings = {{1}, {2}};
  const std::vector<Fix> fixes = {{"pmf"}};
  const Inputs<Ping, Fix> in(pings, fixes);
  EXPECT_EQ(in.get<Ping>().size(), 2U);
  EXPECT_EQ(&in.get<Ping>(), &pings);
  EXPECT_EQ(in.get<Fix>().front().name, "pmf");

  const Inputs<Ping, Fix> none;
  EXPECT_TRUE(none.get<Ping>().empty());
  const Inputs<Ping, Fix> only_pings(std::tuple<const std::vector<Ping>*, const std::vector<Fix>*>(&pings, nullptr));
  EXPECT_EQ(only_pings.get<Ping>().size(), 2U);
  EXPECT_TRUE(only_pings.get<Fix>().empty());
  static_assert(Inputs<Ping, Fix>::kSize == 2);
}

TEST(NodePorts, OutputsKeepTheOrderWrittenPerTypeUntilCleared) {
  Outputs<Ping, Fix> out;
  out.write(Ping{3});
  out.write(Fix{"a"});
  out.write(Ping{1});
  ASSERT_EQ(out.get<Ping>().size(), 2U);
  EXPECT_EQ(out.get<Ping>()[0].stamp, 3);
  EXPECT_EQ(out.get<Ping>()[1].stamp, 1);
  EXPECT_EQ(out.get<Fix>().size(), 1U);
  out.clear();
  EXPECT_TRUE(out.get<Ping>().empty());
  EXPECT_TRUE(out.get<Fix>().empty());
}

}  // namespace
}  // namespace terrlab::node
