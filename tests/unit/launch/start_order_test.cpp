// The start order: every process after each process it depends on (checked on the result, not
// by comparing with a stored order), file order among independent processes, cycles named.
#include <gtest/gtest.h>

#include <algorithm>

#include "launch/start_order.hpp"

namespace hl = helix::launch;

namespace {

hl::ProcessSpec process(std::string name, std::vector<std::string> depends_on = {}) {
  hl::ProcessSpec p;
  p.name = std::move(name);
  p.executable = "x";
  p.depends_on = std::move(depends_on);
  return p;
}

std::size_t position(const std::vector<std::size_t>& order, std::size_t index) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), index) - order.begin());
}

}  // namespace

TEST(StartOrder, IndependentProcessesKeepFileOrder) {
  const auto r = hl::start_order({process("a"), process("b"), process("c")});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.order, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(StartOrder, EveryProcessStartsAfterItsDependencies) {
  // The experiment's shape, listed backwards: controller needs sim, estimator and smoother;
  // smoother needs the library server; estimator needs the sim.
  const std::vector<hl::ProcessSpec> processes = {
      process("controller", {"sim", "estimator", "smoother"}), process("estimator", {"sim"}),
      process("smoother", {"server"}), process("sim"), process("server")};
  const auto r = hl::start_order(processes);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.order.size(), processes.size());
  for (std::size_t i = 0; i < processes.size(); ++i) {
    EXPECT_LT(position(r.order, i), processes.size()) << processes[i].name << " missing";
    for (const std::string& d : processes[i].depends_on) {
      const auto dep = static_cast<std::size_t>(
          std::find_if(processes.begin(), processes.end(),
                       [&](const hl::ProcessSpec& p) { return p.name == d; }) -
          processes.begin());
      EXPECT_LT(position(r.order, dep), position(r.order, i))
          << d << " before " << processes[i].name;
    }
  }
  // Ties in file order: of sim and server (both free), sim is listed first.
  EXPECT_EQ(r.order.front(), 3u);
}

TEST(StartOrder, NamesACycleAndAnUnknownDependency) {
  const auto cycle = hl::start_order(
      {process("free"), process("a", {"c"}), process("b", {"a"}), process("c", {"b"})});
  EXPECT_FALSE(cycle.ok());
  EXPECT_EQ(cycle.reason, "dependency cycle a -> c -> b -> a");
  EXPECT_TRUE(cycle.order.empty());
  const auto unknown = hl::start_order({process("a", {"ghost"})});
  EXPECT_EQ(unknown.reason, "process 'a' depends on unknown process 'ghost'");
}
