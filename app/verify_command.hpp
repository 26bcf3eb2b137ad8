#pragma once
// `ringtwist verify [--json FILE]`: runs the closed-form verification problems (SPEC 6.1-6.5),
// prints the table, optionally writes it as JSON, and returns non-zero if any case fails.
#include <CLI/CLI.hpp>
#include <string>

namespace ringtwist::app {

struct VerifyOptions {
  std::string json_path;
};

void add_verify_command(CLI::App& app, VerifyOptions& options, int& exit_code);

/// Runs the verification; returns the process exit code (0 all pass, 1 some fail).
int run_verify(const VerifyOptions& options);

}  // namespace ringtwist::app
