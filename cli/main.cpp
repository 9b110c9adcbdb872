// flextune: simulate the paper's flexible-joint SCARA under three control
// laws from the command line. Errors go to stderr with a non-zero status:
// 2 for invalid input (the message names the field, the value and the
// limit), 1 for anything else.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "commands.hpp"
#include "flextune/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"FlexTune: vibration control of robots with flexible joints"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flextune 0.1.0");
  const flextune::cli::Command simulate = flextune::cli::add_simulate_command(app);
  const flextune::cli::Command modal = flextune::cli::add_modal_command(app);
  const flextune::cli::Command serve = flextune::cli::add_serve_command(app);
  const flextune::cli::Command sensitivity = flextune::cli::add_sensitivity_command(app);
  const flextune::cli::Command reproduce = flextune::cli::add_reproduce_command(app);
  const flextune::cli::Command identify = flextune::cli::add_identify_command(app);
  const flextune::cli::Command analyze = flextune::cli::add_analyze_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("modal")) return modal();
    if (app.got_subcommand("serve")) return serve();
    if (app.got_subcommand("sensitivity")) return sensitivity();
    if (app.got_subcommand("reproduce")) return reproduce();
    if (app.got_subcommand("identify")) return identify();
    if (app.got_subcommand("analyze")) return analyze();
  } catch (const flextune::ValidationError& e) {
    for (const auto& issue : e.issues()) std::cerr << "flextune: invalid input: " << issue.message() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flextune: error: " << e.what() << '\n';
    return 1;
  }
  return 1;
}
