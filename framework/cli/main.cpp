// trackbed — command line entry. Exit codes: 0 success, 2 bad input, 1 anything else.
#include "framework/cli/commands.h"
#include "common/input_error.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"trackbed — dynamic response of a railway subgrade under heavy-haul trains"};
    app.set_version_flag("--version", std::string("trackbed ") + TRACKBED_VERSION);
    app.require_subcommand(1);

    trackbed::cli::addListCommand(app);
    CLI::App* describe = app.add_subcommand("describe", "Describe a vehicle or a track");
    describe->require_subcommand(1);
    trackbed::cli::addDescribeVehicleCommand(*describe);
    trackbed::cli::addDescribeTrackCommand(*describe);
    trackbed::cli::addStaticCommand(app);
    trackbed::cli::addModesCommand(app);
    trackbed::cli::addExportCommand(app);
    trackbed::cli::addIrregularityCommand(app);
    trackbed::cli::addRunCommand(app);
    trackbed::cli::addBenchCommand(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with exit code 0 in CLI11.
        int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const trackbed::InputError& e) {
        std::fprintf(stderr, "trackbed: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "trackbed: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
