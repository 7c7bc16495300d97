// helix_link_delay QUEUE DELAY_MS: a fixed delay on the packets netfilter queues to QUEUE (an
// iptables NFQUEUE rule in the namespace it runs in), for the namespace tests: this kernel has no
// netem (nor fq, so no tc-bpf departure times either). Each packet's verdict (ACCEPT) is given
// DELAY_MS after it was queued, in arrival order; only the packet's metadata is copied. Runs
// until SIGTERM or SIGINT, then prints how many packets it held and the worst lateness.
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

struct Held {
  std::uint32_t id;
  Clock::time_point due;
};

struct Delay {
  std::chrono::microseconds delay{};
  std::deque<Held> held;
  long packets = 0;
  double worst_late_ms = 0.0;
};

volatile std::sig_atomic_t stop = 0;
void on_signal(int) { stop = 1; }

int on_packet(nfq_q_handle* /*queue*/, nfgenmsg* /*message*/, nfq_data* data, void* user) {
  auto* d = static_cast<Delay*>(user);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(data);
  if (header == nullptr) return 0;
  d->held.push_back({ntohl(header->packet_id), Clock::now() + d->delay});
  ++d->packets;
  return 0;
}

int fail(const char* what) {
  std::fprintf(stderr, "helix_link_delay: %s: %s\n", what, std::strerror(errno));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: helix_link_delay QUEUE DELAY_MS\n");
    return 2;
  }
  const int queue_number = std::atoi(argv[1]);
  const double delay_ms = std::atof(argv[2]);
  if (queue_number < 0 || queue_number > 65535 || !(delay_ms >= 0.0) || delay_ms > 10000.0) {
    std::fprintf(stderr, "helix_link_delay: QUEUE in 0..65535, DELAY_MS in [0, 10000]\n");
    return 2;
  }
  Delay d;
  d.delay = std::chrono::microseconds(static_cast<long>(delay_ms * 1000.0));
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  nfq_handle* handle = nfq_open();
  if (handle == nullptr) return fail("nfq_open");
  nfq_unbind_pf(handle, AF_INET);
  if (nfq_bind_pf(handle, AF_INET) < 0) return fail("nfq_bind_pf");
  nfq_q_handle* queue =
      nfq_create_queue(handle, static_cast<std::uint16_t>(queue_number), &on_packet, &d);
  if (queue == nullptr) return fail("nfq_create_queue");
  if (nfq_set_mode(queue, NFQNL_COPY_META, 0) < 0) return fail("nfq_set_mode");
  nfq_set_queue_maxlen(queue, 65536);
  nfnl_rcvbufsiz(nfq_nfnlh(handle), 16 << 20);
  const int fd = nfq_fd(handle);
  std::printf("link delay ready: queue %d, %.1f ms\n", queue_number, delay_ms);
  std::fflush(stdout);

  alignas(8) char buffer[65536];
  while (stop == 0) {
    int timeout_ms = 100;
    if (!d.held.empty()) {
      const auto wait =
          std::chrono::ceil<std::chrono::milliseconds>(d.held.front().due - Clock::now());
      timeout_ms = static_cast<int>(std::clamp<long>(wait.count(), 0, 100));
    }
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0) {
      for (ssize_t n = 0; (n = recv(fd, buffer, sizeof buffer, MSG_DONTWAIT)) > 0;) {
        nfq_handle_packet(handle, buffer, static_cast<int>(n));
      }
    }
    const auto now = Clock::now();
    while (!d.held.empty() && d.held.front().due <= now) {
      const double late =
          std::chrono::duration<double, std::milli>(now - d.held.front().due).count();
      d.worst_late_ms = std::max(d.worst_late_ms, late);
      nfq_set_verdict(queue, d.held.front().id, NF_ACCEPT, 0, nullptr);
      d.held.pop_front();
    }
  }
  for (const Held& h : d.held) nfq_set_verdict(queue, h.id, NF_ACCEPT, 0, nullptr);
  nfq_destroy_queue(queue);
  nfq_close(handle);
  std::printf("link delay: %ld packets held %.1f ms, the latest %.2f ms late\n", d.packets,
              delay_ms, d.worst_late_ms);
  return 0;
}
