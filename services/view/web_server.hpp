// helix-view's web server (cpp-httplib, Debian's libcpp-httplib-dev): the page and its scripts
// from the web folder, three.js from the folder's node_modules (installed by deploy/setup.sh, so
// the page needs no internet), and the live events as server-sent events on /events, one
// thread per page.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "event_stream.hpp"

namespace httplib {
class Server;
}

namespace helix::view {

struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class WebServer {
 public:
  // Throws ViewError naming a file of the page that is missing from `web_dir`.
  WebServer(EventStream& stream, const std::string& web_dir);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Listens on host:port (port 0: any free one) in a thread of its own; returns the port.
  // Throws ViewError naming host and port when it cannot bind.
  int start(const std::string& host, int port);
  void stop();

 private:
  EventStream& stream_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace helix::view
