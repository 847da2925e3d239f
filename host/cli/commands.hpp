#pragma once
#include <set>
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

// Walks a subcommand's arguments:
//   for (ArgCursor arg(args); arg.next();) if (arg.current() == "-o") out = arg.value(); ...
class ArgCursor {
 public:
  // `repeatable`: the options that may take a value more than once (--set).
  explicit ArgCursor(const Args& args, std::set<std::string> repeatable = {})
      : args_(args), repeatable_(std::move(repeatable)) {}
  bool next() { return ++index_ < args_.size(); }
  const std::string& current() const { return args_[index_]; }
  // The argument after the current option, consumed; a UsageError when there is none, or when
  // the option was given before and is not repeatable (the last would silently win).
  const std::string& value() {
    if (index_ + 1 >= args_.size()) throw UsageError(current() + " needs a value");
    const std::string option = current() == "-o" ? "--output" : current();
    if (!repeatable_.count(option) && !given_.insert(option).second)
      throw UsageError(option + " is given more than once");
    return args_[++index_];
  }
  // For a command with one positional argument: the current one, when it is not an option,
  // into *slot; an unknown option or a second positional argument is a UsageError.
  void positional(std::string* slot) const {
    const std::string& a = current();
    if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    if (!slot->empty()) throw UsageError("unexpected argument '" + a + "'");
    *slot = a;
  }

 private:
  const Args& args_;
  std::set<std::string> repeatable_, given_;
  size_t index_ = static_cast<size_t>(-1);  // next() moves to 0 first
};

int renderCommand(const Args& args);   // render_command.cpp
int devicesCommand(const Args& args);  // devices_command.cpp
int sceneCommand(const Args& args);    // scene_command.cpp
int compareCommand(const Args& args);  // compare_command.cpp

}  // namespace ssao::cli
