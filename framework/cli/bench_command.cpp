// PLACEHOLDER: this command is not built yet; it is replaced by its real implementation.
#include "framework/cli/commands.h"

#include <CLI/CLI.hpp>

#include <stdexcept>

namespace trackbed::cli {

void addBenchCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("bench", "(not yet available)");
    cmd->callback([] { throw std::runtime_error("this command is not available yet"); });
}

} // namespace trackbed::cli
