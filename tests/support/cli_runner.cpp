#include "cli_runner.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "bytes.hpp"

extern char** environ;

namespace ssao::testing {

std::ostream& operator<<(std::ostream& os, const CliRun& r) {
  if (r.exited) return os << "exit " << r.exit_code << ", stderr \"" << r.err << "\"";
  return os << "signal " << r.signal << ", stderr \"" << r.err << "\"";
}

CliProcess startSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
                     const std::vector<std::string>& extra_env, const CliStreams& streams) {
  std::vector<std::string> strings = streams.program;
  if (strings.empty()) strings.push_back(SSAO_CLI);
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings, unset;
  for (const std::string& e : extra_env)
    (e.rfind('!', 0) == 0 ? unset : env_strings).push_back(e[0] == '!' ? e.substr(1) + "=" : e);
  env_strings.push_back(std::string("SSAO=") + SSAO_CLI);
  for (char** e = environ; *e; ++e) {  // the first wins
    const std::string inherited = *e;
    const auto named = [&](const std::string& prefix) { return inherited.rfind(prefix, 0) == 0; };
    if (std::none_of(unset.begin(), unset.end(), named)) env_strings.push_back(inherited);
  }
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  const std::filesystem::path out = capture_dir / "stdout", err = capture_dir / "stderr";
  const auto to = [](const std::filesystem::path& given, const std::filesystem::path& captured) {
    return given.empty() ? captured : given;
  };
  const int created = O_WRONLY | O_CREAT | O_TRUNC;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, to(streams.stdout_to, out).c_str(),
                                   streams.stdout_to.empty() ? created : O_WRONLY, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, to(streams.stderr_to, err).c_str(),
                                   streams.stderr_to.empty() ? created : O_WRONLY | O_NOCTTY, 0644);
  CliProcess process{-1, capture_dir, streams};
  const int spawn_error =
      posix_spawn(&process.pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    ADD_FAILURE() << "cannot start " << argv[0] << ": " << std::strerror(spawn_error);
    process.pid = -1;
  }
  return process;
}

CliRun waitSsao(const CliProcess& process) {
  CliRun r;
  if (process.pid < 0) return r;
  int status = 0;
  while (waitpid(process.pid, &status, 0) < 0) {
    if (errno != EINTR) {
      ADD_FAILURE() << "waitpid: " << std::strerror(errno);
      return r;
    }
  }
  r.exited = WIFEXITED(status);
  if (r.exited) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  if (process.streams.stdout_to.empty()) r.out = readBytes(process.capture_dir / "stdout");
  if (process.streams.stderr_to.empty()) r.err = readBytes(process.capture_dir / "stderr");
  return r;
}

CliRun runSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
               const std::vector<std::string>& extra_env, const std::filesystem::path& stderr_to) {
  CliStreams streams;
  streams.stderr_to = stderr_to;
  return waitSsao(startSsao(args, capture_dir, extra_env, streams));
}

}  // namespace ssao::testing
