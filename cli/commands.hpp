// The subcommands of `flextune`; each registers its options on the CLI11 app
// and returns the function that runs it (exit status).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace flextune::cli {

using Command = std::function<int()>;

Command add_simulate_command(CLI::App& app);
Command add_modal_command(CLI::App& app);
Command add_serve_command(CLI::App& app);
Command add_sensitivity_command(CLI::App& app);
Command add_reproduce_command(CLI::App& app);
Command add_identify_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);

}  // namespace flextune::cli
