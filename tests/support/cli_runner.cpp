#include "cli_runner.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "bytes.hpp"

extern char** environ;

namespace ssao::testing {

std::ostream& operator<<(std::ostream& os, const CliRun& r) {
  if (r.exited) return os << "exit " << r.exit_code << ", stderr \"" << r.err << "\"";
  return os << "signal " << r.signal << ", stderr \"" << r.err << "\"";
}

CliRun runSsao(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
               const std::vector<std::string>& extra_env, const std::filesystem::path& stderr_to) {
  std::vector<std::string> strings = {SSAO_CLI};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings(extra_env);
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);  // the first wins
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  const std::filesystem::path out = capture_dir / "stdout", err = capture_dir / "stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (stderr_to.empty())
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  else
    posix_spawn_file_actions_addopen(&actions, 2, stderr_to.c_str(), O_WRONLY | O_NOCTTY, 0);
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  CliRun r;
  if (spawn_error != 0) {
    ADD_FAILURE() << "cannot start " << SSAO_CLI << ": " << std::strerror(spawn_error);
    return r;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      ADD_FAILURE() << "waitpid: " << std::strerror(errno);
      return r;
    }
  }
  r.exited = WIFEXITED(status);
  if (r.exited) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readBytes(out);
  if (stderr_to.empty()) r.err = readBytes(err);
  return r;
}

}  // namespace ssao::testing
