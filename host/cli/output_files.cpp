#include "output_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ssao/error.hpp"

namespace ssao::cli {

namespace fs = std::filesystem;

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw Error("cannot write '" + path + "'");
}

StagedOutputs::~StagedOutputs() {
  for (const std::string& path : staged_) std::remove(path.c_str());
}

std::string StagedOutputs::stage(const std::string& target) {
  targets_.push_back(target);
  staged_.push_back(target + ".partial-" + std::to_string(::getpid()));
  return staged_.back();
}

void StagedOutputs::commit() {
  for (size_t i = 0; i < staged_.size(); ++i)
    if (std::rename(staged_[i].c_str(), targets_[i].c_str()) != 0)
      throw Error("cannot move the output into place at '" + targets_[i] + "'");
  staged_.clear();
}

}  // namespace ssao::cli
