// orehold: DEM of granular cargo in a ship's hold. `orehold --help` lists the subcommands.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.h"
#include "errors.h"

int main(int argc, char** argv)
{
    CLI::App app{"orehold: wall and floor pressure of granular cargo by the discrete element method (2D)"};
    app.require_subcommand(1);

    oh::RunArgs run;
    CLI::App* run_cmd = app.add_subcommand("run", "run a scenario file");
    run_cmd->add_option("file", run.file, "scenario (.toml)")->required()->check(CLI::ExistingFile);
    run_cmd->add_option("--set", run.sets, "override a key, e.g. --set 'contact.friction_particle=\"20 deg\"'");
    run_cmd->add_option("--out", run.out_dir, "run folder (default: runs/<scenario name>)");
    run_cmd->add_option("--seed", run.seed, "random seed (overrides the file's)")->check(CLI::NonNegativeNumber);
    run_cmd->add_option("--stop-at", run.stop_at_s, "stop as on Ctrl-C at this simulated time, s (testing)");
    run_cmd->add_flag("--quiet", run.quiet, "no progress output");

    std::string check_file;
    std::vector<std::string> check_sets;
    CLI::App* check_cmd = app.add_subcommand("check", "validate a scenario and print its derived numbers");
    check_cmd->add_option("file", check_file, "scenario (.toml)")->required()->check(CLI::ExistingFile);
    check_cmd->add_option("--set", check_sets, "override a key");

    std::string resume_dir;
    bool resume_quiet = false;
    CLI::App* resume_cmd = app.add_subcommand("resume", "continue a run from its last checkpoint");
    resume_cmd->add_option("dir", resume_dir, "run folder")->required()->check(CLI::ExistingDirectory);
    resume_cmd->add_flag("--quiet", resume_quiet, "no progress output");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    try {
        if (*run_cmd) return oh::runCommand(run);
        if (*check_cmd) return oh::checkCommand(check_file, check_sets);
        return oh::resumeCommand(resume_dir, resume_quiet);
    } catch (const oh::InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const oh::SimulationError& e) {
        std::fprintf(stderr, "run failed: %s\n", e.what());
        return 3;
    } catch (const oh::OutputError& e) {
        std::fprintf(stderr, "output failed: %s\n", e.what());
        return 4;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 3;
    }
}
