#include "web_server.hpp"

#include <httplib.h>

#include <filesystem>

namespace helix::view {

namespace {

namespace fs = std::filesystem;

std::string sse(const ViewEvent& e) { return "event: " + e.name + "\ndata: " + e.data + "\n\n"; }

bool send(httplib::DataSink& sink, const std::vector<ViewEvent>& events) {
  for (const ViewEvent& e : events) {
    const std::string text = sse(e);
    if (!sink.write(text.data(), text.size())) return false;
  }
  return true;
}

// One page's connection: joined once (a snapshot), then the events as they come.
struct Page {
  bool joined = false;
  std::uint64_t next = 0;
  int idle = 0;  // reads without an event since the last keep-alive
};

}  // namespace

WebServer::WebServer(EventStream& stream, const std::string& web_dir)
    : stream_(stream), server_(std::make_unique<httplib::Server>()) {
  const fs::path web(web_dir);
  const fs::path three = web / "node_modules" / "three";
  for (const fs::path& needed :
       {web / "index.html", web / "view.js", three / "build" / "three.module.js"}) {
    if (!fs::is_regular_file(needed)) {
      throw ViewError("the page's file " + needed.string() + " is missing" +
                      (needed.string().find("node_modules") != std::string::npos
                           ? " (run `npm ci` in " + web.string() + "; deploy/setup.sh does)"
                           : std::string()));
    }
  }
  // SO_REUSEADDR only: cpp-httplib's default adds SO_REUSEPORT, with which a second helix-view
  // on a port in use would share it (each page served by either) instead of being refused.
  server_->set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server_->set_file_extension_and_mimetype_mapping("js", "text/javascript");
  server_->set_mount_point("/vendor/three", three.string());
  server_->set_mount_point("/", web.string());
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    auto page = std::make_shared<Page>();
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream", [this, page](std::size_t, httplib::DataSink& sink) {
          std::vector<ViewEvent> events;
          if (!page->joined) {
            if (!stream_.join(events, page->next, std::chrono::milliseconds(1000))) {
              return sink.is_writable();  // no publish yet (or stopping): try again
            }
            page->joined = true;
            return send(sink, events);
          }
          switch (stream_.read(page->next, events, std::chrono::milliseconds(100))) {
            case EventStream::Read::kEvents:
              page->idle = 0;
              return send(sink, events);
            case EventStream::Read::kBehind:
              page->joined = false;  // too slow a page: a new snapshot replaces what it has
              return send(sink, {{"reset", "{}"}});
            case EventStream::Read::kTimeout:
              if (++page->idle >= 50) {  // 5 s: a comment, so a closed page is noticed
                page->idle = 0;
                static constexpr char kAlive[] = ": alive\n\n";
                return sink.write(kAlive, sizeof kAlive - 1);
              }
              return sink.is_writable();
            case EventStream::Read::kStopped:
              break;
          }
          sink.done();
          return false;
        });
  });
}

WebServer::~WebServer() { stop(); }

int WebServer::start(const std::string& host, int port) {
  const int bound = port == 0                           ? server_->bind_to_any_port(host)
                    : server_->bind_to_port(host, port) ? port
                                                        : -1;
  if (bound <= 0) {
    throw ViewError("cannot listen on " + host + ":" + std::to_string(port) +
                    " (in use, or not an address of this host)");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  return bound;
}

void WebServer::stop() {
  stream_.stop();
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace helix::view
