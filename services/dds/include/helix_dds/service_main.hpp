// The one body of every service's main(): shutdown signals blocked before any DDS thread
// exists, the command line declared and parsed, the service built and run. A parse error
// prints CLI11's message (and --help its help); any other exception prints "NAME: what" on
// stderr and gives exit status 1. No exception escapes main.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace helix::dds {

// declare adds the options to the app (their targets outlive the call: locals of main);
// run is called after a successful parse and returns the exit status.
int service_main(int argc, char** argv, const char* name, const char* description,
                 const std::function<void(CLI::App&)>& declare,
                 const std::function<int()>& run) noexcept;

// The same for a service whose command line fills one Options struct: declare(app, options)
// adds the options, run(options) builds and runs the service.
template <class Options>
int service_main(int argc, char** argv, const char* name, const char* description,
                 void (*declare)(CLI::App&, Options&), int (*run)(Options&)) noexcept {
  Options options;
  return service_main(
      argc, argv, name, description, [&](CLI::App& app) { declare(app, options); },
      [&] { return run(options); });
}

}  // namespace helix::dds
