// DDS-Security over real DDS (README "Security", domains 200-205). The files
// deploy/security/make-security.sh makes pass the checks, their permissions follow the topic
// catalog, and each way of breaking a file is refused naming it. helix-sim, secure, applies the
// controller identity's commands and none of: a participant without a certificate, an identity
// with a valid certificate but forged permissions; an identity without the permission cannot
// even create the writer. A plan written securely is not on the wire in clear. Each property has
// a plain control run that shows the check can fail.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <netinet/ip.h>
#include <netinet/udp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "controlPubSubTypes.h"
#include "executables.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/errors.hpp"
#include "helix_dds/security.hpp"
#include "helix_dds/topic_catalog.hpp"
#include "process.hpp"
#include "sample_trajectory.hpp"
#include "vehiclePubSubTypes.h"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace helix::test::executables;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace hd = helix::dds;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Runs a command to its end; its exit status, its output on failure.
void run(const std::vector<std::string>& argv) {
  Process p(argv, {});
  const int status = p.wait(60s);
  ASSERT_EQ(status, 0) << p.output();
}

// The identities of the catalog (writers and readers).
std::vector<std::string> catalog_identities() {
  std::vector<std::string> out;
  for (const auto& t : hd::topic_catalog()) {
    for (std::string_view list : {t.writers, t.readers}) {
      for (const std::string& name : hd::identities_of(list)) {
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
      }
    }
  }
  return out;
}

bool lists(std::string_view list, const std::string& identity) {
  const auto names = hd::identities_of(list);
  return std::find(names.begin(), names.end(), identity) != names.end();
}

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hd::disable_intraprocess_delivery();  // the tests hold several participants each
    root_ = fs::temp_directory_path() / ("helix-security-test-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    Process make({"/bin/bash", kSource + "/deploy/security/make-security.sh", dir(), "--days", "30",
                  "--helix", kHelix},
                 {});
    made_ = make.wait(120s) == 0;
    make_output_ = make.output();
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override { ASSERT_TRUE(made_) << make_output_; }

  static std::string dir() { return (root_ / "sec").string(); }

  // A copy of the security folder to break.
  static fs::path copy(const std::string& name) {
    const fs::path to = root_ / name;
    fs::remove_all(to);
    fs::copy(dir(), to, fs::copy_options::recursive);
    return to;
  }

  // A CA nobody trusts: its certificate and key in `folder`.
  static void make_stranger_ca(const fs::path& folder) {
    fs::create_directories(folder);
    run({"/usr/bin/openssl", "ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out",
         (folder / "stranger.key").string()});
    run({"/usr/bin/openssl", "req", "-x509", "-new", "-key", (folder / "stranger.key").string(),
         "-sha256", "-days", "30", "-subj", "/O=stranger/CN=stranger CA", "-out",
         (folder / "stranger.pem").string()});
  }

  // Re-issues `identity`'s certificate in `folder`, signed by `ca`/`ca_key`, valid `days`.
  static void reissue(const fs::path& folder, const std::string& identity, const fs::path& ca,
                      const fs::path& ca_key, const std::string& days) {
    const fs::path id = folder / identity;
    run({"/usr/bin/openssl", "req", "-new", "-key", (id / "key.pem").string(), "-subj",
         "/O=helix/CN=" + identity, "-out", (id / "cert.csr").string()});
    run({"/usr/bin/openssl", "x509", "-req", "-in", (id / "cert.csr").string(), "-CA", ca.string(),
         "-CAkey", ca_key.string(), "-CAcreateserial", "-CAserial", (folder / "t.srl").string(),
         "-days", days, "-out", (id / "cert.pem").string()});
  }

  static void sign(const fs::path& in, const fs::path& out, const fs::path& ca,
                   const fs::path& key) {
    run({"/usr/bin/openssl", "smime", "-sign", "-in", in.string(), "-text", "-out", out.string(),
         "-signer", ca.string(), "-inkey", key.string()});
  }

  // What check_security_files says of `identity` in `folder` ("" when it passes).
  static std::string refusal(const fs::path& folder, const std::string& identity) {
    try {
      hd::check_security_files({folder.string(), identity});
    } catch (const hd::DdsError& e) {
      return e.what();
    }
    return "";
  }

  static fs::path root_;
  static bool made_;
  static std::string make_output_;
};

fs::path Security::root_;
bool Security::made_ = false;
std::string Security::make_output_;

TEST_F(Security, EveryIdentityOfTheCatalogPassesItsChecks) {
  const auto identities = catalog_identities();
  EXPECT_EQ(identities.size(), 8u);
  for (const auto& identity : identities) {
    EXPECT_EQ(refusal(dir(), identity), "") << identity;
  }
}

TEST_F(Security, EachIdentityMayWriteAndReadExactlyWhatTheCatalogSays) {
  for (const auto& identity : catalog_identities()) {
    const std::string xml = read_text(fs::path(dir()) / identity / "permissions.xml");
    const auto section = [&xml](const std::string& tag) {
      const auto begin = xml.find("<" + tag + ">");
      if (begin == std::string::npos) return std::string();
      return xml.substr(begin, xml.find("</" + tag + ">") - begin);
    };
    const std::string publish = section("publish"), subscribe = section("subscribe");
    for (const auto& t : hd::topic_catalog()) {
      const std::string element = "<topic>" + std::string(t.name) + "</topic>";
      EXPECT_EQ(publish.find(element) != std::string::npos, lists(t.writers, identity))
          << identity << " publishing " << t.name;
      EXPECT_EQ(subscribe.find(element) != std::string::npos, lists(t.readers, identity))
          << identity << " subscribing to " << t.name;
    }
    EXPECT_NE(xml.find("<subject_name>CN=" + identity + ",O=helix</subject_name>"),
              std::string::npos);
    EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  }
}

TEST_F(Security, EachBrokenFileIsRefusedNamingIt) {
  const std::string id = "helix-controller";
  const fs::path strangers = root_ / "strangers";
  make_stranger_ca(strangers);
  {
    const fs::path f = copy("no-key");
    fs::remove(f / id / "key.pem");
    EXPECT_EQ(refusal(f, id),
              "DDS-Security: private key '" + (f / id / "key.pem").string() + "' does not exist");
  }
  {
    const fs::path f = copy("expired");
    reissue(f, id, f / "ca.pem", f / "private" / "ca.key", "-1");
    EXPECT_NE(
        refusal(f, id).find("certificate '" + (f / id / "cert.pem").string() + "' expired on "),
        std::string::npos)
        << refusal(f, id);
  }
  {
    const fs::path f = copy("stranger-cert");
    reissue(f, id, strangers / "stranger.pem", strangers / "stranger.key", "30");
    EXPECT_NE(
        refusal(f, id).find("certificate '" + (f / id / "cert.pem").string() +
                            "' is not signed by the project CA '" + (f / "ca.pem").string() + "'"),
        std::string::npos)
        << refusal(f, id);
  }
  {
    const fs::path f = copy("stranger-governance");
    sign(f / "governance.xml", f / "governance.p7s", strangers / "stranger.pem",
         strangers / "stranger.key");
    EXPECT_EQ(refusal(f, id), "DDS-Security: governance '" + (f / "governance.p7s").string() +
                                  "' is not signed by the permissions CA '" +
                                  (f / "ca.pem").string() + "'");
  }
  {
    const fs::path f = copy("tampered-permissions");
    std::string text = read_text(f / id / "permissions.p7s");
    const auto at = text.find("<default>DENY</default>");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 23, "<default>ALLOW</default>");
    write_text(f / id / "permissions.p7s", text);
    EXPECT_EQ(refusal(f, id),
              "DDS-Security: permissions '" + (f / id / "permissions.p7s").string() +
                  "' is not signed by the permissions CA '" + (f / "ca.pem").string() + "'");
  }
  {
    const fs::path f = copy("other-key");
    fs::copy_file(f / "helix-cli" / "key.pem", f / id / "key.pem",
                  fs::copy_options::overwrite_existing);
    EXPECT_EQ(refusal(f, id), "DDS-Security: private key '" + (f / id / "key.pem").string() +
                                  "' does not belong to certificate '" +
                                  (f / id / "cert.pem").string() + "'");
  }
  {
    const fs::path f = copy("other-permissions");
    fs::copy_file(f / "helix-observer" / "permissions.p7s", f / id / "permissions.p7s",
                  fs::copy_options::overwrite_existing);
    EXPECT_EQ(refusal(f, id), "DDS-Security: permissions '" +
                                  (f / id / "permissions.p7s").string() +
                                  "' hold no grant for 'CN=helix-controller,O=helix' (the "
                                  "certificate's subject)");
  }
  EXPECT_EQ(refusal(dir(), "helix-intruder"),
            "DDS-Security: identity 'helix-intruder' has no folder in '" + dir() +
                "' (make it with deploy/security/make-security.sh)");
}

TEST_F(Security, AServiceGivenBadSecurityRefusesToStartNamingTheProblem) {
  const fs::path f = copy("expired-sim");
  reissue(f, "helix-sim", f / "ca.pem", f / "private" / "ca.key", "-1");
  auto env = isolated_dds_env(200);
  {
    Process sim({kSim, "--mode", "lockstep", "--duration", "1", "--security", f.string()}, env);
    EXPECT_EQ(sim.wait(30s), 1);
    EXPECT_NE(sim.output().find("certificate '" + (f / "helix-sim" / "cert.pem").string() +
                                "' expired on "),
              std::string::npos)
        << sim.output();
  }
  env["HELIX_SECURITY_DIR"] = (root_ / "nowhere").string();
  Process smoother({kSmoother}, env);
  EXPECT_EQ(smoother.wait(30s), 1);
  EXPECT_NE(smoother.output().find("security folder '" + (root_ / "nowhere").string() +
                                   "' (from HELIX_SECURITY_DIR) does not exist"),
            std::string::npos)
      << smoother.output();
}

// Who else tries to command the vehicle.
enum class Stranger {
  kNoCertificate,      // a plain participant
  kForgedPermissions,  // helix-observer's real certificate, permissions signed by its own CA
};

struct Commanded {
  std::size_t states = 0;            // VehicleState samples received during the commanding
  std::size_t stranger_applied = 0;  // of them, with the stranger's controls
  int controller_matched = 0, stranger_matched = 0;
};

hd::ParticipantOptions options_on(int domain, const std::string& name,
                                  const hd::SecurityOptions& security) {
  hd::ParticipantOptions o;
  o.domain_id = domain;
  o.qos_file = hd::resolve_qos_file("");
  o.name = name;
  o.security = security;
  return o;
}

helix::ActuatorCommand command(const helix::Controls& u, std::uint64_t k) {
  helix::ActuatorCommand c;
  c.schema_version(helix::SCHEMA_VERSION);
  c.vehicle_id("lynx-1");
  c.sequence_number(k);
  c.control_mode(helix::CONTROL_MODE_MANUAL);
  c.controls(u);
  return c;
}

// helix-sim in real time, held on its trim by the controller's identity while `stranger` sends
// the trim + 0.05 rad of longitudinal cyclic; both at 50 Hz for 3 s.
Commanded command_with_a_stranger(int domain, const std::string& security_dir,
                                  const std::string& forged_dir, Stranger stranger) {
  const bool secure = !security_dir.empty();
  auto env = isolated_dds_env(domain);
  if (secure) env["HELIX_SECURITY_DIR"] = security_dir;
  Process sim({kSim, "--mode", "realtime", "--duration", "30", "--run-id", "security", "--config",
               kSource + "/deploy/sim/quiet.yaml"},
              env);
  const auto as = [&](const std::string& identity) {
    return secure ? hd::SecurityOptions{security_dir, identity} : hd::SecurityOptions{};
  };
  hd::Participant watcher(options_on(domain, "helix-cli/watcher", as("helix-cli")));
  hd::Participant controller(options_on(domain, "helix-controller/test", as("helix-controller")));
  // The stranger speaks the transport of the system it attacks (the secure profile: unicast
  // discovery on the loopback), so that only security keeps it out.
  hd::ParticipantOptions stranger_options = options_on(
      domain, "stranger",
      stranger == Stranger::kNoCertificate ? hd::SecurityOptions{}
                                           : hd::SecurityOptions{forged_dir, "helix-observer"});
  if (secure) stranger_options.profile = std::string(hd::kSecureParticipantProfile);
  hd::Participant intruder(stranger_options);
  hd::Reader<helix::VehicleStatePubSubType> states(watcher, helix::TOPIC_VEHICLE_STATE);
  hd::Writer<helix::ActuatorCommandPubSubType> legit(controller, helix::TOPIC_ACTUATOR_COMMAND);
  hd::Writer<helix::ActuatorCommandPubSubType> forged(intruder, helix::TOPIC_ACTUATOR_COMMAND);
  Commanded c;
  helix::VehicleState s;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!(states.take(s, 100ms) && s.vehicle_id().to_string() == "lynx-1") &&
         std::chrono::steady_clock::now() < deadline) {
  }
  EXPECT_TRUE(legit.wait_for_matched(1, 20s)) << sim.output();
  const helix::Controls trim = s.controls();
  helix::Controls pushed = trim;
  pushed.a1(trim.a1() + 0.05);
  for (std::uint64_t k = 0; k < 150; ++k) {
    legit.write(command(trim, k));
    forged.write(command(pushed, k));
    std::this_thread::sleep_for(20ms);
    while (states.take(s)) {
      ++c.states;
      if (std::abs(s.controls().a1() - trim.a1()) > 0.005) ++c.stranger_applied;
    }
  }
  c.controller_matched = legit.matched();
  c.stranger_matched = forged.matched();
  std::printf(
      "%s sim: %zu states, %zu with the stranger's controls; writers matched: controller "
      "%d, stranger %d\n",
      secure ? "secure" : "plain", c.states, c.stranger_applied, c.controller_matched,
      c.stranger_matched);
  sim.terminate();
  EXPECT_EQ(sim.wait(20s), 0) << sim.output();
  return c;
}

TEST_F(Security, AParticipantWithoutACertificateCannotCommandTheSim) {
  const Commanded c = command_with_a_stranger(201, dir(), "", Stranger::kNoCertificate);
  EXPECT_GT(c.states, 100u);
  EXPECT_EQ(c.controller_matched, 1);
  EXPECT_EQ(c.stranger_matched, 0);
  EXPECT_EQ(c.stranger_applied, 0u);
}

TEST_F(Security, APlainSimIsCommandedByAnyone) {
  const Commanded c = command_with_a_stranger(202, "", "", Stranger::kNoCertificate);
  EXPECT_GT(c.states, 100u);
  EXPECT_EQ(c.stranger_matched, 1);
  EXPECT_GT(c.stranger_applied, 10u);
}

TEST_F(Security, AnIdentityWithoutWritePermissionCannotCreateTheWriter) {
  hd::Participant observer(
      options_on(203, "helix-observer/test", hd::SecurityOptions{dir(), "helix-observer"}));
  hd::Reader<helix::VehicleStatePubSubType> allowed(observer, helix::TOPIC_VEHICLE_STATE);
  try {
    hd::Writer<helix::ActuatorCommandPubSubType> writer(observer, helix::TOPIC_ACTUATOR_COMMAND);
    FAIL() << "helix-observer created a writer on helix/actuator_command";
  } catch (const hd::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("could not create a writer on 'helix/actuator_command'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("identity 'helix-observer'"), std::string::npos);
  }
}

TEST_F(Security, ForgedPermissionsOnARealCertificateAreRefusedByTheSim) {
  // The observer's real certificate and key, the project CA as identity CA, and its own
  // permissions CA that signs a governance and permissions letting it publish the commands.
  const fs::path f = copy("forged");
  make_stranger_ca(f / "forger");
  fs::copy_file(f / "forger" / "stranger.pem", f / "permissions_ca.pem");
  std::string permissions = read_text(f / "helix-observer" / "permissions.xml");
  const auto at = permissions.find("<subscribe>");
  ASSERT_NE(at, std::string::npos);
  permissions.insert(at,
                     "<publish><topics><topic>helix/actuator_command</topic></topics></publish>");
  write_text(f / "helix-observer" / "permissions.xml", permissions);
  sign(f / "helix-observer" / "permissions.xml", f / "helix-observer" / "permissions.p7s",
       f / "forger" / "stranger.pem", f / "forger" / "stranger.key");
  sign(f / "governance.xml", f / "governance.p7s", f / "forger" / "stranger.pem",
       f / "forger" / "stranger.key");
  ASSERT_EQ(refusal(f, "helix-observer"), "");  // consistent in itself: only the peers can tell
  const Commanded c = command_with_a_stranger(204, dir(), f.string(), Stranger::kForgedPermissions);
  EXPECT_GT(c.states, 100u);
  EXPECT_EQ(c.controller_matched, 1);
  EXPECT_EQ(c.stranger_matched, 0);
  EXPECT_EQ(c.stranger_applied, 0u);
}

// The UDP payloads to a domain's RTPS ports (7400 + 250 d ... + 249) seen on the loopback
// interface, captured with a packet socket (needs CAP_NET_RAW) until stop().
class LoopbackCapture {
 public:
  explicit LoopbackCapture(int domain)
      : low_(7400 + 250 * domain), high_(7400 + 250 * domain + 249) {
    fd_ = socket(AF_PACKET, SOCK_DGRAM, htons(ETH_P_IP));
    if (fd_ < 0) return;
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_IP);
    addr.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    timeval timeout{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] { loop(); });
  }
  ~LoopbackCapture() {
    stop();
    if (fd_ >= 0) close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  void loop() {
    std::vector<unsigned char> packet(70000);
    while (running_) {
      const ssize_t n = recv(fd_, packet.data(), packet.size(), 0);
      if (n < static_cast<ssize_t>(sizeof(iphdr))) continue;
      const auto* ip = reinterpret_cast<const iphdr*>(packet.data());
      const std::size_t header = 4u * ip->ihl;
      if (ip->protocol != IPPROTO_UDP || static_cast<std::size_t>(n) < header + sizeof(udphdr)) {
        continue;
      }
      const auto* udp = reinterpret_cast<const udphdr*>(packet.data() + header);
      const int port = ntohs(udp->dest);
      if (port < low_ || port > high_ || bytes_.size() > (64u << 20)) continue;
      bytes_.insert(bytes_.end(), packet.begin() + static_cast<long>(header + sizeof(udphdr)),
                    packet.begin() + n);
    }
  }

  int low_, high_;
  int fd_ = -1;
  std::atomic<bool> running_{true};
  std::thread thread_;
  std::vector<unsigned char> bytes_;
};

struct Wire {
  std::size_t bytes = 0;
  std::size_t samples = 0, in_clear = 0;  // plan samples, whose r_ned.x bytes were seen
};

// The sample trajectory written (helix-smoother's identity) and read back (helix-controller's)
// by two helix_dds_probe processes over UDP (the default profile has no shared memory), captured
// on the loopback.
Wire plan_on_the_wire(int domain, const std::string& security_dir) {
  auto env = isolated_dds_env(domain);
  if (!security_dir.empty()) env["HELIX_SECURITY_DIR"] = security_dir;
  constexpr std::size_t kPoints = 200;
  LoopbackCapture capture(domain);
  EXPECT_TRUE(capture.ok());
  {
    Process writer({kDdsProbe, "write-trajectory", "--points", std::to_string(kPoints), "--hold-ms",
                    "20000", "--identity", "helix-smoother"},
                   env);
    Process reader({kDdsProbe, "read-trajectory", "--points", std::to_string(kPoints),
                    "--timeout-ms", "20000", "--identity", "helix-controller"},
                   env);
    EXPECT_EQ(reader.wait(30s), 0) << reader.output() << writer.output();
    writer.terminate();
    EXPECT_EQ(writer.wait(10s), 0) << writer.output();
  }
  capture.stop();
  Wire w;
  w.bytes = capture.bytes().size();
  const auto& bytes = capture.bytes();
  // The trajectory held by name: a range-for over a temporary's samples() read freed stack
  // (found by the sanitizer pass on the integration tests).
  const helix::PlannedTrajectory written = helix::test::sample_trajectory(kPoints);
  for (const auto& sample : written.samples()) {
    const double x = sample.r_ned().x();
    unsigned char pattern[sizeof x];
    std::memcpy(pattern, &x, sizeof x);
    ++w.samples;
    if (std::search(bytes.begin(), bytes.end(), std::begin(pattern), std::end(pattern)) !=
        bytes.end()) {
      ++w.in_clear;
    }
  }
  return w;
}

bool may_capture() {
  const int fd = socket(AF_PACKET, SOCK_DGRAM, htons(ETH_P_IP));
  if (fd < 0) return false;
  close(fd);
  return true;
}

TEST_F(Security, ThePlanIsNotOnTheWireInClear) {
  if (!may_capture()) GTEST_SKIP() << "capturing the loopback needs CAP_NET_RAW (CI runs as root)";
  const Wire w = plan_on_the_wire(205, dir());
  EXPECT_GT(w.bytes, 200u * 100u);  // the plan went over the captured interface
  EXPECT_EQ(w.samples, 200u);
  EXPECT_EQ(w.in_clear, 0u);
  std::printf("secure: %zu bytes captured, %zu of %zu plan samples in clear\n", w.bytes, w.in_clear,
              w.samples);
}

TEST_F(Security, APlainPlanIsOnTheWireInClear) {
  if (!may_capture()) GTEST_SKIP() << "capturing the loopback needs CAP_NET_RAW (CI runs as root)";
  const Wire w = plan_on_the_wire(206, "");
  EXPECT_EQ(w.samples, 200u);
  EXPECT_GE(w.in_clear, w.samples * 9 / 10);  // a double cut by a datagram boundary is missed
  std::printf("plain: %zu bytes captured, %zu of %zu plan samples in clear\n", w.bytes, w.in_clear,
              w.samples);
}

}  // namespace
