#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace ssao::testing {

// The outcome of one run of the ssao binary.
struct CliRun {
  bool exited = false;  // false: killed by a signal (or never started)
  int exit_code = -1;   // valid when exited
  int signal = 0;       // valid when !exited
  std::string out, err;
};

std::ostream& operator<<(std::ostream& os, const CliRun& r);

// Runs `ssao ARGS...` (the binary of the build, SSAO_CLI) without a shell: stdin from
// /dev/null, stdout and stderr captured through files `capture_dir`/stdout and /stderr.
// extra_env entries ("NAME=VALUE") take precedence over the inherited environment. With
// stderr_to (a terminal's device, say), stderr goes there instead and `err` stays empty.
CliRun runSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
               const std::vector<std::string>& extra_env = {},
               const std::filesystem::path& stderr_to = {});

}  // namespace ssao::testing
