#pragma once
// Subcommands of the discoverage command line: wiring only, no algorithms.

#include <CLI/CLI.hpp>

#include <functional>

namespace dc::app {

/// Registers `run`; the returned callable executes it after parsing and returns the exit code.
std::function<int()> addRunCommand(CLI::App& app);
/// Registers `strategies` (lists strategies and their tunables).
std::function<int()> addStrategiesCommand(CLI::App& app);

/// Registers `batch`, `merge` and `report` (batch_command.cpp); the callable returns -1 when
/// none of them was given.
std::function<int()> addBatchCommands(CLI::App& app);

/// Registers `demo` (demo_command.cpp): the paper's figures from the bundled scenarios.
std::function<int()> addDemoCommand(CLI::App& app);
/// Registers `bench` (bench_command.cpp): per-phase timing without output files.
std::function<int()> addBenchCommand(CLI::App& app);

/// Registers `plot` (plot_command.cpp): a chart of two columns of a CSV file.
std::function<int()> addPlotCommand(CLI::App& app);

/// Registers `generate` (generate_command.cpp): a seeded map with narrow structures.
std::function<int()> addGenerateCommand(CLI::App& app);

/// Directory of the bundled maps and scenarios.
std::filesystem::path dataDirectory();

}  // namespace dc::app
