#pragma once
#include <sys/types.h>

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

// Where a run's standard streams go, besides the defaults of runSsao.
struct CliStreams {
  std::filesystem::path stdout_to;  // e.g. /dev/full; empty: captured
  std::filesystem::path stderr_to;  // e.g. a terminal's device; empty: captured
  // The program and its first arguments, before the CLI's: empty runs the CLI itself; {"/bin/sh",
  // "-c", SCRIPT, "sh"} runs SCRIPT with the CLI's arguments as "$@" and $SSAO as the CLI.
  std::vector<std::string> program;
};

// Runs `ssao ARGS...` (the binary of the build, SSAO_CLI) without a shell: stdin from
// /dev/null, stdout and stderr captured through files `capture_dir`/stdout and /stderr.
// extra_env entries ("NAME=VALUE") take precedence over the inherited environment; "!NAME"
// leaves NAME out of it. With
// stderr_to (a terminal's device, say), stderr goes there instead and `err` stays empty.
CliRun runSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
               const std::vector<std::string>& extra_env = {},
               const std::filesystem::path& stderr_to = {});

// The same in two steps, for a test that acts while the CLI runs (sends it a signal, say).
struct CliProcess {
  pid_t pid = -1;
  std::filesystem::path capture_dir;
  CliStreams streams;
};
CliProcess startSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
                     const std::vector<std::string>& extra_env = {},
                     const CliStreams& streams = {});
CliRun waitSsao(const CliProcess& process);

}  // namespace ssao::testing
