#include "helix_dds/service_main.hpp"

#include <exception>
#include <iostream>

#include "helix_dds/shutdown.hpp"

namespace helix::dds {

int service_main(int argc, char** argv, const char* name, const char* description,
                 const std::function<void(CLI::App&)>& declare,
                 const std::function<int()>& run) noexcept {
  try {
    block_shutdown_signals();
    CLI::App app{description};
    try {
      declare(app);
      app.parse(argc, argv);
      return run();
    } catch (const CLI::ParseError& e) {
      return app.exit(e);
    } catch (const std::exception& e) {
      std::cerr << name << ": " << e.what() << std::endl;
      return 1;
    }
  } catch (...) {
    return 1;  // not even the message could be printed
  }
}

}  // namespace helix::dds
