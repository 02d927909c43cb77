#pragma once
// Subcommands of the `coons` tool. Each Add*Command registers one subcommand on `app`; when
// it runs, it stores its exit code in `exitCode` (0 ok, 1 bad input, 2 usage, 3 internal).

#include <CLI/CLI.hpp>

namespace coons::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

void AddExportCommand(CLI::App& app, int& exitCode);
void AddRenderCommand(CLI::App& app, int& exitCode);
void AddInfoCommand(CLI::App& app, int& exitCode);
void AddVoxelizeCommand(CLI::App& app, int& exitCode);

}  // namespace coons::app
