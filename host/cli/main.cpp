// The ssao command line. Exit codes: 0 success, 1 an error in the input or while working,
// 2 a usage error. Every error is one line on stderr; no output file is left behind on failure.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/temporary_file.hpp"
#include "options.hpp"
#include "ssao/error.hpp"

namespace ssao::cli {
namespace {

struct Command {
  const char* name;
  int (*run)(const Args&);
};

const Command kCommands[] = {
    {"render", renderCommand},
    {"devices", devicesCommand},
    {"scene", sceneCommand},
    {"compare", compareCommand},
};

}  // namespace
}  // namespace ssao::cli

namespace ssao::cli {
namespace {

int run(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return 0;
  }
  const Args rest(args.begin() + 1, args.end());
  for (const Command& c : kCommands)
    if (args[0] == c.name) return c.run(rest);
  throw UsageError("unknown command '" + args[0] + "' (try --help)");
}

// What was printed must have arrived: a full disk or a closed pipe behind stdout is an error.
void checkStandardOutput() {
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout)
    throw Error(std::string("cannot write to standard output: ") +
                (errno ? std::strerror(errno) : "write error"));
}

}  // namespace
}  // namespace ssao::cli

int main(int argc, char** argv) {
  using namespace ssao::cli;
  const std::vector<std::string> args(argv + 1, argv + argc);
  ssao::removeTemporaryFilesOnSignals();
  try {
    const int status = run(args);
    checkStandardOutput();
    return status;
  } catch (const UsageError& e) {
    std::cerr << "ssao: " << ssao::oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ssao: " << ssao::oneLine(e.what()) << "\n";
    return 1;
  }
}
