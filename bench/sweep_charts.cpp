#include "sweep_charts.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ssao/error.hpp"

#ifndef SSAO_GNUPLOT_DIR
#error "SSAO_GNUPLOT_DIR: the directory of the gnuplot scripts"
#endif

namespace ssao::bench {
namespace {

namespace fs = std::filesystem;

// A gnuplot string literal: single-quoted, single quotes dropped.
std::string quoted(std::string text) {
  std::string out = "'";
  for (char c : text)
    if (c != '\'' && c != '\n') out += c;
  return out + "'";
}

std::ofstream open(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path.string());
  out.precision(6);
  return out;
}

void run(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start gnuplot");
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) == 127)
    throw Error("gnuplot is not installed (apt-get install gnuplot-nox)");
  if (WEXITSTATUS(status) != 0) throw Error("gnuplot failed on " + args.back());
}

// Draws `chart` (gnuplot/<chart>.gp) as dir/<chart>.png and .svg.
void draw(const SweepResult& r, const fs::path& dir, const std::string& chart,
          const std::string& variables) {
  for (const char* fmt : {"png", "svg"}) {
    const std::string common =
        "fmt=" + quoted(fmt) + "; outfile=" + quoted((dir / (chart + "." + fmt)).string()) +
        "; scripts=" + quoted(SSAO_GNUPLOT_DIR) + "; datadir=" + quoted(dir.string()) +
        "; device=" + quoted(r.device) + "; date=" + quoted(r.date) + "; ";
    run({"gnuplot", "-e", common + variables, std::string(SSAO_GNUPLOT_DIR) + "/" + chart + ".gp"});
  }
}

void pareto(const SweepResult& r, const fs::path& dir) {
  std::ofstream data = open(dir / "pareto.dat");
  std::string names;
  for (const Method& m : methods()) {
    data << "# " << m.name << "\n";
    for (const ConfigResult& c : r.configs)
      if (c.config.vars.r_ssao_method == m.id)
        data << c.total_ms << " " << c.accuracy.mean_rmse << " \"" << c.config.name << "\"\n";
    data << "\n\n";
    names += (names.empty() ? "" : " ") + std::string(m.name);
  }
  std::ofstream front = open(dir / "front.dat");
  for (const ConfigResult* c : paretoFront(r.configs))
    front << c->total_ms << " " << c->accuracy.mean_rmse << "\n";
  std::ostringstream vars;
  vars << "methods=" << quoted(names) << "; noao=" << r.no_ao.mean_rmse;
  data.close();
  front.close();
  draw(r, dir, "pareto", vars.str());
}

void passes(const SweepResult& r, const fs::path& dir) {
  std::vector<const ConfigResult*> presets;
  for (const ConfigResult& c : r.configs)
    if (!c.config.preset.empty()) presets.push_back(&c);
  std::vector<std::string> names;
  for (const ConfigResult* c : presets)
    for (const PassTime& p : c->passes)
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  std::ofstream data = open(dir / "passes.dat");
  data << "preset";
  for (const std::string& n : names) data << " " << n;
  data << "\n";
  for (const ConfigResult* c : presets) {
    data << "\"" << c->config.preset << "\"";
    for (const std::string& n : names) data << " " << c->passMs(n);
    data << "\n";
  }
  data.close();
  draw(r, dir, "passes", "ncol=" + std::to_string(names.size() + 1));
}

// Writes the series as data blocks and returns the gnuplot variables `<prefix>names`, `a`, `b`.
std::string scalingBlocks(const std::vector<ScalingSeries>& series, const fs::path& path,
                          const std::string& prefix) {
  std::ofstream data = open(path);
  std::ostringstream names, a, b;
  for (const ScalingSeries& s : series) {
    data << "# " << s.name << "\n";
    for (size_t i = 0; i < s.x.size(); ++i) data << s.x[i] << " " << s.ms[i] << "\n";
    data << "\n\n";
    names << (names.tellp() ? " " : "") << s.name;
    a << (a.tellp() ? " " : "") << s.fit.prefactor;
    b << (b.tellp() ? " " : "") << s.fit.exponent;
  }
  return prefix + "names=" + quoted(names.str()) + "; " + prefix + "a=" + quoted(a.str()) + "; " +
         prefix + "b=" + quoted(b.str()) + "; ";
}

void scaling(const SweepResult& r, const fs::path& dir) {
  const std::string vars = scalingBlocks(r.pixel_scaling, dir / "scaling_pixels.dat", "p") +
                           scalingBlocks(r.ray_scaling, dir / "scaling_rays.dat", "r");
  draw(r, dir, "scaling", vars);
}

}  // namespace

void writeCharts(const SweepResult& result, const fs::path& dir) {
  pareto(result, dir);
  passes(result, dir);
  scaling(result, dir);
}

}  // namespace ssao::bench
