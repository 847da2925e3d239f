#pragma once
#include <string>
#include <vector>

namespace ssao::cli {

// True when a and b name the same file (existing or not).
bool samePath(const std::string& a, const std::string& b);

// Writes text to path; throws ssao::Error on failure.
void writeText(const std::string& path, const std::string& text);

// All outputs of a render are first written beside their targets under temporary names, and
// renamed into place only once every one of them was written: a failure leaves neither a
// partial set of outputs nor a damaged earlier one.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  // The temporary path to write `target` to.
  std::string stage(const std::string& target);
  // Renames every staged file onto its target.
  void commit();

 private:
  std::vector<std::string> targets_, staged_;
};

}  // namespace ssao::cli
