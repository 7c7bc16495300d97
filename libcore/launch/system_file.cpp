// System file parsing (yaml-cpp), with errors naming the file and the field.
#include "launch/system_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config/yaml_fields.hpp"
#include "launch/start_order.hpp"

namespace helix::launch {

namespace {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parsing state: the file's name, for the messages.
class Parser {
 public:
  explicit Parser(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(origin_ + ": " + field + ": " + what);
  }

  void keys(const YAML::Node& map, const std::string& field,
            const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(field, "expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (allowed.count(key) == 0) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(field.empty() ? key : field + "." + key,
             "unknown field (expected one of " + list + ")");
      }
    }
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a string");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(field, "must be finite");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(field, "must be > 0 s, got " + node.Scalar());
    return value;
  }

  std::string name(const YAML::Node& node, const std::string& field) const {
    std::string value = text(node, field);
    if (value.empty() || value.size() > 64) fail(field, "must have 1 to 64 characters");
    for (const char c : value) {
      const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
      if (!allowed || value == "." || value == "..") {
        fail(field, "'" + value + "' may hold only letters, digits, '_', '-' and '.'");
      }
    }
    return value;
  }

  std::vector<std::string> list(const YAML::Node& node, const std::string& field) const {
    std::vector<std::string> out;
    if (!node) return out;
    if (!node.IsSequence()) fail(field, "expected a list");
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(text(node[i], field + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  std::vector<std::pair<std::string, std::string>> env(const YAML::Node& node,
                                                       const std::string& field) const {
    std::vector<std::pair<std::string, std::string>> out;
    if (!node) return out;
    if (!node.IsMap()) fail(field, "expected a mapping NAME: value");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (key.empty() || key.find('=') != std::string::npos) {
        fail(field, "'" + key + "' is not an environment variable name");
      }
      out.emplace_back(key, text(kv.second, field + "." + key));
    }
    return out;
  }

  HealthLevel level(const YAML::Node& node, const std::string& field) const {
    const std::string value = text(node, field);
    if (value == "OK") return HealthLevel::kOk;
    if (value == "DEGRADED") return HealthLevel::kDegraded;
    if (value == "STARTING") return HealthLevel::kStarting;
    fail(field, "expected OK, DEGRADED or STARTING, got '" + value + "'");
  }

  void readiness(const YAML::Node& node, const std::string& field, ProcessSpec& p) const {
    if (!node) return;  // started
    if (node.IsScalar()) {
      if (node.Scalar() != "started") {
        fail(field, "expected 'started' or {health: SERVICE, states: [...], timeout: S}, got '" +
                        node.Scalar() + "'");
      }
      return;
    }
    keys(node, field, {"health", "states", "timeout"});
    if (!node["health"]) fail(field + ".health", "missing field (the Health.service to wait for)");
    p.ready = Readiness::kHealthy;
    p.health_service = text(node["health"], field + ".health");
    const auto star = p.health_service.find('*');
    if (p.health_service.empty() || p.health_service.size() > 64 ||
        (star != std::string::npos && star + 1 != p.health_service.size())) {
      fail(field + ".health", "'" + p.health_service +
                                  "' must be a service name of 1 to 64 characters, '*' only last");
    }
    if (const YAML::Node states = node["states"]) {
      if (!states.IsSequence() || states.size() == 0) fail(field + ".states", "expected a list");
      p.ready_states.clear();
      for (std::size_t i = 0; i < states.size(); ++i) {
        p.ready_states.push_back(level(states[i], field + ".states[" + std::to_string(i) + "]"));
      }
    }
    if (node["timeout"]) p.ready_timeout = positive(node["timeout"], field + ".timeout");
  }

  ProcessSpec process(const YAML::Node& node, const std::string& field) const {
    keys(node, field, {"name", "executable", "args", "env", "depends_on", "ready"});
    ProcessSpec p;
    if (!node["name"]) fail(field + ".name", "missing field");
    p.name = name(node["name"], field + ".name");
    if (!node["executable"]) fail(field + ".executable", "missing field");
    p.executable = text(node["executable"], field + ".executable");
    if (p.executable.empty()) fail(field + ".executable", "is empty");
    p.args = list(node["args"], field + ".args");
    p.env = env(node["env"], field + ".env");
    p.depends_on = list(node["depends_on"], field + ".depends_on");
    readiness(node["ready"], field + ".ready", p);
    return p;
  }

  JobSpec job(const YAML::Node& node, const std::string& field) const {
    keys(node, field, {"name", "executable", "args", "env", "timeout"});
    JobSpec j;
    if (!node["name"]) fail(field + ".name", "missing field");
    j.name = name(node["name"], field + ".name");
    if (!node["executable"]) fail(field + ".executable", "missing field");
    j.executable = text(node["executable"], field + ".executable");
    if (j.executable.empty()) fail(field + ".executable", "is empty");
    j.args = list(node["args"], field + ".args");
    j.env = env(node["env"], field + ".env");
    if (node["timeout"]) j.timeout = positive(node["timeout"], field + ".timeout");
    return j;
  }

  SystemFile system(const YAML::Node& root) const {
    if (!root || root.IsNull()) fail("(top)", "the file is empty");
    keys(root, "", {"name", "domain", "stop_grace", "vars", "processes", "jobs"});
    SystemFile s;
    s.name = std::filesystem::path(origin_).stem().string();
    if (root["name"]) s.name = name(root["name"], "name");
    if (root["domain"]) {
      const double d = number(root["domain"], "domain");
      if (d != std::floor(d) || d < 0 || d > 232) fail("domain", "expected an integer in 0..232");
      s.domain = static_cast<int>(d);
    }
    if (root["stop_grace"]) s.stop_grace = positive(root["stop_grace"], "stop_grace");
    if (const YAML::Node vars = root["vars"]) {
      if (!vars.IsMap()) fail("vars", "expected a mapping NAME: value");
      for (const auto& kv : vars) {
        const std::string key = kv.first.Scalar();
        if (kv.second.IsNull()) {
          s.required_vars.push_back(key);
        } else {
          s.vars[key] = text(kv.second, "vars." + key);
        }
      }
    }
    const YAML::Node processes = root["processes"];
    if (!processes || !processes.IsSequence() || processes.size() == 0) {
      fail("processes", "expected a list of at least one process");
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < processes.size(); ++i) {
      const std::string field = "processes[" + std::to_string(i) + "]";
      s.processes.push_back(process(processes[i], field));
      if (!names.insert(s.processes.back().name).second) {
        fail(field + ".name", "'" + s.processes.back().name + "' is used twice");
      }
    }
    if (const YAML::Node jobs = root["jobs"]) {
      if (!jobs.IsSequence()) fail("jobs", "expected a list");
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        const std::string field = "jobs[" + std::to_string(i) + "]";
        s.jobs.push_back(job(jobs[i], field));
        if (!names.insert(s.jobs.back().name).second) {
          fail(field + ".name", "'" + s.jobs.back().name + "' is used twice");
        }
      }
    }
    for (std::size_t i = 0; i < s.processes.size(); ++i) {
      const ProcessSpec& p = s.processes[i];
      for (std::size_t k = 0; k < p.depends_on.size(); ++k) {
        const std::string& d = p.depends_on[k];
        const std::string field =
            "processes[" + std::to_string(i) + "].depends_on[" + std::to_string(k) + "]";
        bool known = false;
        for (const ProcessSpec& q : s.processes) known = known || q.name == d;
        if (!known) fail(field, "unknown process '" + d + "'");
        if (d == p.name) fail(field, "'" + d + "' depends on itself");
      }
    }
    if (const StartOrder order = start_order(s.processes); !order.ok()) {
      fail("processes", order.reason);
    }
    return s;
  }

 private:
  std::string origin_;
};

std::string replaced(const std::string& text, const std::map<std::string, std::string>& vars,
                     const std::string& field, const std::string& origin) {
  Substituted s = substitute(text, vars);
  if (!s.ok()) throw Error(origin + ": " + field + ": " + s.reason);
  return s.text;
}

void replace_all(std::string& executable, std::vector<std::string>& args,
                 std::vector<std::pair<std::string, std::string>>& env,
                 const std::map<std::string, std::string>& vars, const std::string& field,
                 const std::string& origin) {
  executable = replaced(executable, vars, field + ".executable", origin);
  for (std::size_t i = 0; i < args.size(); ++i) {
    args[i] = replaced(args[i], vars, field + ".args[" + std::to_string(i) + "]", origin);
  }
  for (auto& [key, value] : env) value = replaced(value, vars, field + ".env." + key, origin);
}

}  // namespace

const char* to_string(HealthLevel level) {
  switch (level) {
    case HealthLevel::kStarting:
      return "STARTING";
    case HealthLevel::kOk:
      return "OK";
    case HealthLevel::kDegraded:
      return "DEGRADED";
    case HealthLevel::kError:
      return "ERROR";
    case HealthLevel::kStopping:
      return "STOPPING";
  }
  return "?";
}

SystemFileResult parse_system(const std::string& yaml_text, const std::string& origin) {
  SystemFileResult result;
  try {
    result.system =
        Parser(origin).system(config::YamlFields<Error>(origin).parse(yaml_text, "not valid YAML"));
  } catch (const Error& e) {
    result.reason = e.what();
  } catch (const YAML::Exception& e) {
    result.reason = origin + ": not valid YAML: " + e.what();
  }
  return result;
}

SystemFileResult load_system_file(const std::string& path) {
  std::string text;
  try {
    text = config::read_text_file<Error>(path, "cannot be read");
  } catch (const Error& e) {
    SystemFileResult result;
    result.reason = e.what();
    return result;
  }
  return parse_system(text, path);
}

Substituted substitute(const std::string& text, const std::map<std::string, std::string>& vars) {
  Substituted out;
  std::size_t at = 0;
  while (at < text.size()) {
    if (text.compare(at, 3, "$${") == 0) {
      out.text += "${";
      at += 3;
      continue;
    }
    if (text.compare(at, 2, "${") != 0) {
      out.text += text[at++];
      continue;
    }
    const std::size_t end = text.find('}', at + 2);
    if (end == std::string::npos) {
      return {text, "unterminated '${' in '" + text + "'"};
    }
    const std::string name = text.substr(at + 2, end - at - 2);
    const auto found = vars.find(name);
    if (found == vars.end()) {
      std::string known;
      for (const auto& [k, v] : vars) known += (known.empty() ? "" : ", ") + k;
      return {text, "unknown variable '${" + name + "}' (known: " + known + ")"};
    }
    out.text += found->second;
    at = end + 1;
  }
  return out;
}

SystemFileResult substitute(const SystemFile& system,
                            const std::map<std::string, std::string>& variables,
                            const std::string& origin) {
  SystemFileResult result;
  result.system = system;
  try {
    std::map<std::string, std::string> vars = variables;
    for (const std::string& name : system.required_vars) {
      if (variables.count(name) == 0) {
        throw Error(origin + ": vars." + name + ": has no value: give one with --var " + name +
                    "=VALUE");
      }
    }
    for (const auto& [name, value] : system.vars) {
      if (variables.count(name) == 0)
        vars[name] = replaced(value, variables, "vars." + name, origin);
    }
    for (std::size_t i = 0; i < result.system.processes.size(); ++i) {
      ProcessSpec& p = result.system.processes[i];
      const std::string field = "processes[" + std::to_string(i) + "]";
      replace_all(p.executable, p.args, p.env, vars, field, origin);
      p.health_service = replaced(p.health_service, vars, field + ".ready.health", origin);
    }
    for (std::size_t i = 0; i < result.system.jobs.size(); ++i) {
      JobSpec& j = result.system.jobs[i];
      replace_all(j.executable, j.args, j.env, vars, "jobs[" + std::to_string(i) + "]", origin);
    }
  } catch (const Error& e) {
    result.reason = e.what();
  }
  return result;
}

bool health_service_matches(const std::string& pattern, const std::string& service) {
  if (!pattern.empty() && pattern.back() == '*') {
    return service.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
  }
  return pattern == service;
}

}  // namespace helix::launch
