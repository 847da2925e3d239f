#pragma once
#include <stdexcept>
#include <string>
#include <vector>

// The subcommands of the ssao command line. Each takes the arguments after its name, returns the
// exit code on success and throws on failure (UsageError: exit 2; anything else: exit 1).
namespace ssao::cli {

// A usage error: unknown option, missing argument, bad --set. Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Args = std::vector<std::string>;

int renderCommand(const Args& args);   // render_command.cpp
int devicesCommand(const Args& args);  // devices_command.cpp
int sceneCommand(const Args& args);    // scene_command.cpp
int compareCommand(const Args& args);  // compare_command.cpp

}  // namespace ssao::cli
