// trackbed bench …: the benchmarks are a program of their own, `trackbed-bench`, built from
// bench/ (bench/README.md), because they measure particular scenarios and couplings and the
// framework names none. `trackbed bench ARGS…` replaces this process by that program with the
// same ARGS, so its output, exit code and signals are the benchmark's own. The program is
// looked for in the folder of the running `trackbed` executable (build tree: BUILD/bin;
// installed: PREFIX/bin), never on PATH, so a `trackbed` runs the benchmarks built with it.
#include "framework/cli/commands.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace trackbed::cli {

namespace {

// The program bench/coupled/CMakeLists.txt builds beside `trackbed`.
constexpr const char* kBenchProgram = "trackbed-bench";

// The folder of the running executable, through Linux's /proc/self/exe (symbolic links
// resolved, so a `trackbed` linked into another folder still finds its own benchmarks).
fs::path executableFolder() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (error) throw std::runtime_error("bench: cannot locate the running trackbed (/proc/self/exe: " +
                                        error.message() + ")");
    return self.parent_path();
}

[[noreturn]] void runBenchProgram(const std::vector<std::string>& arguments) {
    const fs::path program = executableFolder() / kBenchProgram;
    if (!fs::exists(program)) {
        throw std::runtime_error("bench: the benchmark program \"" + program.string() +
                                 "\" is missing (it is built with -DTRACKBED_BUILD_BENCH=ON, the "
                                 "default, as the target " + kBenchProgram +
                                 ", and installed beside trackbed)");
    }
    std::vector<std::string> args{program.string()};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    throw std::runtime_error("bench: cannot run \"" + program.string() + "\": " + std::strerror(errno));
}

} // namespace

void addBenchCommand(CLI::App& app) {
    CLI::App* bench = app.add_subcommand(
        "bench", "Benchmarks of the coupled run (bench/README.md; `trackbed bench --help` lists them)");
    // Every argument after `bench`, --help included, belongs to the benchmark program.
    bench->prefix_command();
    bench->allow_extras();
    bench->set_help_flag();
    bench->callback([bench] { runBenchProgram(bench->remaining()); });
}

} // namespace trackbed::cli
