#pragma once
// sweep.csv (one row per configuration) and sweep.json (everything) of a sweep.
#include <filesystem>

#include "sweep_result.hpp"

namespace ssao::bench {

void writeCsv(const SweepResult& result, const std::filesystem::path& path);
void writeJson(const SweepResult& result, const std::filesystem::path& path);

}  // namespace ssao::bench
