// helix: the user-facing command line. Subcommand groups register themselves
// (commands.hpp); every failure prints "helix: <reason>" and exits non-zero.
#include <exception>
#include <iostream>

#include "commands.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"helix: way-point paths smoothed with motion primitives, and flown"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(HELIX_VERSION));
  helix::cli::add_topics_command(app);
  helix::cli::add_kinematics_command(app);
  helix::cli::add_dds_command(app);
  helix::cli::add_model_command(app);
  helix::cli::add_library_command(app);
  helix::cli::add_plan_command(app);
  helix::cli::add_controller_command(app);
  helix::cli::add_estimator_command(app);
  helix::cli::add_report_command(app);
  helix::cli::add_control_command(app);
  helix::cli::add_launch_command(app);
  helix::cli::add_record_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown subcommand as "a subcommand is required": name it.
    if (const auto rest = app.remaining(true); !rest.empty() && e.get_exit_code() != 0) {
      std::cerr << "helix: unknown subcommand or argument '" << rest.front()
                << "' (see helix --help)\n";
      return e.get_exit_code();
    }
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "helix: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    return 1;  // not even the message could be printed
  }
}
