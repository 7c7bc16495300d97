// The system file: a complete file read field by field, every kind of bad input rejected with
// a reason naming the file and the field, and ${NAME} substitution.
#include <gtest/gtest.h>

#include "launch/system_file.hpp"

namespace hl = helix::launch;

namespace {

const char* kDemoSystem = R"(
name: demo
domain: 7
stop_grace: 2.5
vars:
  library: ${run_dir}/lib.helixlib
  mission: reference.yaml
processes:
  - name: server
    executable: helix-library-server
    args: [--library, "${library}"]
    env: {HELIX_LOG: "${run_dir}/x", OTHER: plain}
    ready: {health: "helix-library-server/*", timeout: 12}
  - name: smoother
    executable: /opt/helix/bin/helix-smoother
    depends_on: [server]
    ready: {health: helix-smoother, states: [OK, DEGRADED]}
  - name: monitor
    executable: helix
    args: [dds, monitor]
    ready: started
jobs:
  - name: plan
    executable: helix
    args: [plan, --remote, --mission, "${system_dir}/${mission}", --domain, "${domain}"]
    timeout: 30
)";

hl::SystemFileResult parsed(const std::string& text) { return hl::parse_system(text, "sys.yaml"); }

// The reason parsing `text` gives (empty when it is accepted).
std::string reason(const std::string& text) { return parsed(text).reason; }

const std::string kMinimal = "processes:\n  - {name: a, executable: x}\n";

}  // namespace

TEST(SystemFile, ReadsEveryField) {
  const auto r = parsed(kDemoSystem);
  ASSERT_TRUE(r.ok()) << r.reason;
  const hl::SystemFile& s = r.system;
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.domain, 7);
  EXPECT_EQ(s.stop_grace, 2.5);
  ASSERT_EQ(s.processes.size(), 3u);
  const hl::ProcessSpec& server = s.processes[0];
  EXPECT_EQ(server.executable, "helix-library-server");
  EXPECT_EQ(server.args, (std::vector<std::string>{"--library", "${library}"}));
  ASSERT_EQ(server.env.size(), 2u);
  EXPECT_EQ(server.ready, hl::Readiness::kHealthy);
  EXPECT_EQ(server.health_service, "helix-library-server/*");
  EXPECT_EQ(server.ready_states, (std::vector<hl::HealthLevel>{hl::HealthLevel::kOk}));
  EXPECT_EQ(server.ready_timeout, 12.0);
  const hl::ProcessSpec& smoother = s.processes[1];
  EXPECT_EQ(smoother.depends_on, (std::vector<std::string>{"server"}));
  EXPECT_EQ(smoother.ready_states,
            (std::vector<hl::HealthLevel>{hl::HealthLevel::kOk, hl::HealthLevel::kDegraded}));
  EXPECT_EQ(smoother.ready_timeout, 30.0);  // default
  EXPECT_EQ(s.processes[2].ready, hl::Readiness::kStarted);
  ASSERT_EQ(s.jobs.size(), 1u);
  EXPECT_EQ(s.jobs[0].timeout, 30.0);
}

TEST(SystemFile, NameDefaultsToTheFileStem) {
  const auto r = hl::parse_system(kMinimal, "/some/where/experiment.yaml");
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.system.name, "experiment");
  EXPECT_EQ(r.system.domain, -1);
  EXPECT_EQ(r.system.processes[0].ready, hl::Readiness::kStarted);
}

TEST(SystemFile, BadInputNamesTheFileAndTheField) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"", "sys.yaml: (top): the file is empty"},
      {"processes: []\n", "sys.yaml: processes: expected a list of at least one process"},
      {kMinimal + "colour: red\n", "sys.yaml: colour: unknown field"},
      {"processes:\n  - {name: a}\n", "sys.yaml: processes[0].executable: missing field"},
      {"processes:\n  - {executable: x}\n", "sys.yaml: processes[0].name: missing field"},
      {"processes:\n  - {name: a, executable: x, restart: always}\n",
       "sys.yaml: processes[0].restart: unknown field"},
      {"processes:\n  - {name: 'a b', executable: x}\n",
       "sys.yaml: processes[0].name: 'a b' may hold only"},
      {"processes:\n  - {name: ../a, executable: x}\n", "processes[0].name: '../a' may hold only"},
      {"processes:\n  - {name: a, executable: x}\n  - {name: a, executable: y}\n",
       "sys.yaml: processes[1].name: 'a' is used twice"},
      {kMinimal + "jobs:\n  - {name: a, executable: y}\n",
       "sys.yaml: jobs[0].name: 'a' is used twice"},
      {"processes:\n  - {name: a, executable: x, depends_on: [b]}\n",
       "sys.yaml: processes[0].depends_on[0]: unknown process 'b'"},
      {"processes:\n  - {name: a, executable: x, depends_on: [a]}\n",
       "sys.yaml: processes[0].depends_on[0]: 'a' depends on itself"},
      {"processes:\n  - {name: a, executable: x, depends_on: [b]}\n"
       "  - {name: b, executable: x, depends_on: [a]}\n",
       "sys.yaml: processes: dependency cycle a -> b -> a"},
      {"processes:\n  - {name: a, executable: x, args: --flag}\n",
       "sys.yaml: processes[0].args: expected a list"},
      {"processes:\n  - {name: a, executable: x, env: [A]}\n",
       "sys.yaml: processes[0].env: expected a mapping NAME: value"},
      {"processes:\n  - {name: a, executable: x, ready: healthy}\n",
       "sys.yaml: processes[0].ready: expected 'started' or {health"},
      {"processes:\n  - {name: a, executable: x, ready: {timeout: 3}}\n",
       "sys.yaml: processes[0].ready.health: missing field"},
      {"processes:\n  - {name: a, executable: x, ready: {health: 'a*b'}}\n",
       "sys.yaml: processes[0].ready.health: 'a*b' must be"},
      {"processes:\n  - {name: a, executable: x, ready: {health: s, states: [ERROR]}}\n",
       "sys.yaml: processes[0].ready.states[0]: expected OK, DEGRADED or STARTING, got 'ERROR'"},
      {"processes:\n  - {name: a, executable: x, ready: {health: s, timeout: 0}}\n",
       "sys.yaml: processes[0].ready.timeout: must be > 0 s, got 0"},
      {"processes:\n  - {name: a, executable: x, ready: {health: s, timeout: soon}}\n",
       "sys.yaml: processes[0].ready.timeout: expected a number, got 'soon'"},
      {kMinimal + "domain: 233\n", "sys.yaml: domain: expected an integer in 0..232"},
      {kMinimal + "domain: 4.5\n", "sys.yaml: domain: expected an integer in 0..232"},
      {kMinimal + "stop_grace: -1\n", "sys.yaml: stop_grace: must be > 0 s"},
      {kMinimal + "jobs:\n  - {name: j, executable: y, timeout: -2}\n",
       "sys.yaml: jobs[0].timeout: must be > 0 s"},
      {"processes: [\n", "sys.yaml: not valid YAML"},
  };
  for (const Case& c : cases) {
    const std::string r = reason(c.text);
    EXPECT_NE(r.find(c.expected), std::string::npos) << "input:\n" << c.text << "\nreason: " << r;
  }
}

TEST(SystemFile, AMissingFileIsNamed) {
  const auto r = hl::load_system_file("/nonexistent/system.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, "/nonexistent/system.yaml: cannot be read");
}

TEST(SystemFile, SubstitutesBuiltinsThenTheFilesVars) {
  const auto r = parsed(kDemoSystem);
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto s = hl::substitute(
      r.system, {{"run_dir", "/runs/1"}, {"domain", "42"}, {"system_dir", "/deploy"}}, "sys.yaml");
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.system.processes[0].args[1], "/runs/1/lib.helixlib");  // a var built on run_dir
  EXPECT_EQ(s.system.processes[0].env[0].second, "/runs/1/x");
  EXPECT_EQ(s.system.processes[0].env[1].second, "plain");
  EXPECT_EQ(s.system.jobs[0].args[3], "/deploy/reference.yaml");
  EXPECT_EQ(s.system.jobs[0].args[5], "42");
  // A value given to the launcher (--var) wins over the file's default.
  const auto o = hl::substitute(
      r.system,
      {{"run_dir", "/r"}, {"domain", "1"}, {"system_dir", "/d"}, {"mission", "short-climb.yaml"}},
      "sys.yaml");
  ASSERT_TRUE(o.ok()) << o.reason;
  EXPECT_EQ(o.system.jobs[0].args[3], "/d/short-climb.yaml");
}

TEST(SystemFile, AnUnknownVariableNamesTheField) {
  const auto r = parsed("processes:\n  - {name: a, executable: x, args: [ok, '${gains}']}\n");
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto s = hl::substitute(r.system, {{"run_dir", "/r"}}, "sys.yaml");
  EXPECT_EQ(s.reason,
            "sys.yaml: processes[0].args[1]: unknown variable '${gains}' (known: run_dir)");
}

TEST(SystemFile, ARequiredVariableMustBeGiven) {
  const auto r = parsed(
      "vars: {library: ~}\nprocesses:\n  - {name: a, executable: x, args: ['${library}']}\n");
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.system.required_vars, (std::vector<std::string>{"library"}));
  EXPECT_EQ(hl::substitute(r.system, {{"run_dir", "/r"}}, "sys.yaml").reason,
            "sys.yaml: vars.library: has no value: give one with --var library=VALUE");
  const auto given = hl::substitute(r.system, {{"library", "/l.helixlib"}}, "sys.yaml");
  ASSERT_TRUE(given.ok()) << given.reason;
  EXPECT_EQ(given.system.processes[0].args[0], "/l.helixlib");
}

TEST(SystemFile, SubstitutionOfText) {
  const std::map<std::string, std::string> vars{{"a", "1"}, {"bb", "two"}};
  EXPECT_EQ(hl::substitute("${a}-${bb}${a}", vars).text, "1-two1");
  EXPECT_EQ(hl::substitute("no references $HOME", vars).text, "no references $HOME");
  EXPECT_EQ(hl::substitute("$${a} is ${a}", vars).text, "${a} is 1");
  EXPECT_EQ(hl::substitute("${a", vars).reason, "unterminated '${' in '${a'");
  EXPECT_FALSE(hl::substitute("${}", vars).ok());
}

TEST(SystemFile, HealthServicePatterns) {
  EXPECT_TRUE(hl::health_service_matches("helix-smoother", "helix-smoother"));
  EXPECT_FALSE(hl::health_service_matches("helix-smoother", "helix-smoother/2"));
  EXPECT_FALSE(hl::health_service_matches("helix-sim/lynx-1", "helix-sim/lynx-2"));
  EXPECT_TRUE(hl::health_service_matches("helix-library-server/*", "helix-library-server/paper"));
  EXPECT_FALSE(hl::health_service_matches("helix-library-server/*", "helix-library-server"));
  EXPECT_TRUE(hl::health_service_matches("*", "anything"));
}

TEST(SystemFile, TheExperimentsSystemFileIsValid) {
  const auto r = hl::load_system_file(HELIX_EXPERIMENT_SYSTEM);
  ASSERT_TRUE(r.ok()) << r.reason;
  // The recorder (helix record), then the five services, every one ready by health.
  const std::vector<std::string> expected = {"helix",           "helix-library-server",
                                             "helix-smoother",  "helix-sim",
                                             "helix-estimator", "helix-controller"};
  ASSERT_EQ(r.system.processes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(r.system.processes[i].executable, expected[i]);
    EXPECT_EQ(r.system.processes[i].ready, hl::Readiness::kHealthy) << expected[i];
  }
  // The library and the gains must be given; the rest has defaults.
  EXPECT_EQ(r.system.required_vars, (std::vector<std::string>{"library", "gains"}));
  const std::map<std::string, std::string> builtins = {
      {"run_dir", "/r"}, {"domain", "42"}, {"system_dir", "/d"}};
  EXPECT_FALSE(hl::substitute(r.system, builtins, HELIX_EXPERIMENT_SYSTEM).ok());
  auto given = builtins;
  given["library"] = "/l";
  given["gains"] = "/g";
  const auto s = hl::substitute(r.system, given, HELIX_EXPERIMENT_SYSTEM);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.system.processes[3].health_service, "helix-sim/lynx-1");
  EXPECT_EQ(s.system.jobs.front().args[1], "--remote");
}
