// ssao_stability: where screen-space AO fails, per method and mode, against ray-traced ground
// truth. Prints one table (each case's figure against its threshold) and exits 1 when a figure
// is outside its threshold.
//
//   ssao_stability [--group NAME]... [--set NAME=VALUE]... [--markdown] [--device SUBSTRING]
//                  [--list] [--build]
//
// --set applies an SSAOSettings field or config variable to every run, after the case's own
// settings: what a change would do to the table (ctest's stability.can_fail uses it).
// --build only builds the kernels of every mode into the kernel cache (ctest's fixture).
#include <chrono>
#include <iostream>
#include <set>

#include "ssao/error.hpp"
#include "table.hpp"

using namespace ssao::stability;

int main(int argc, char** argv) {
  std::set<std::string> groups;
  bool markdown = false, list = false, build = false;
  std::string device;
  std::vector<std::pair<std::string, std::string>> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--group" || a == "--device") && i + 1 < argc) {
      (a == "--group" ? static_cast<void>(groups.insert(argv[++i]))
                      : static_cast<void>(device = argv[++i]));
    } else if (a == "--set" && i + 1 < argc &&
               std::string(argv[i + 1]).find('=') != std::string::npos) {
      const std::string set = argv[++i];
      sets.emplace_back(set.substr(0, set.find('=')), set.substr(set.find('=') + 1));
    } else if (a == "--markdown") {
      markdown = true;
    } else if (a == "--list") {
      list = true;
    } else if (a == "--build") {
      build = true;
    } else {
      std::cerr << "usage: ssao_stability [--group NAME]... [--set NAME=VALUE]... [--markdown] "
                   "[--device SUBSTRING] [--list] [--build]\n";
      return 2;
    }
  }
  const std::vector<Case> cases = allCases();
  std::set<std::string> known;
  std::vector<std::string> ordered;
  for (const Case& c : cases)
    if (known.insert(c.group).second) ordered.push_back(c.group);
  if (list) {
    for (const std::string& g : ordered) std::cout << g << "\n";
    return 0;
  }
  for (const std::string& g : groups)
    if (!known.count(g)) {
      std::cerr << "ssao_stability: no group named '" << g << "'\n";
      return 2;
    }
  try {
    const auto start = std::chrono::steady_clock::now();
    Context context(device);
    context.setOverrides(sets);
    if (build) {
      buildEveryMode(context);
      return 0;
    }
    std::vector<Case> run;
    for (const Case& c : cases)
      if (groups.empty() || groups.count(c.group)) run.push_back(c);
    run.push_back(validityCase(groups.size() == 1 ? *groups.begin() : "all"));
    std::vector<Row> rows;
    bool pass = true;
    for (const Case& c : run) {
      rows.push_back(measure(context, c));
      for (const Cell& cell : rows.back().cells) pass = pass && cell.pass;
    }
    printTable(std::cout, rows, markdown);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "ssao_stability: " << rows.size() << " rows in " << seconds << " s, "
              << (pass ? "all within their thresholds" : "some outside their thresholds") << "\n";
    return pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "ssao_stability: " << e.what() << "\n";
    return 1;
  }
}
