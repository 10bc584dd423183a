// in_turn: runs commands in turn (A B C A B C ...), a given number of rounds, and prints each
// command's median wall time and the median and spread of its per-round ratio to the first
// command, and the median ratio of CPU time (user + system; the kernel counts it in ticks, so it
// says little about runs of a few milliseconds, but much less disturbed by other load). Runs
// taken minutes apart on these shared VMs differ by more than the effects we measure; runs in
// turn see the same load, so their ratios hold.
//
// Usage: in_turn [--rounds N] [--warmup N] [--remove FILE]... LABEL=COMMAND ...
//   COMMAND is split on spaces and run directly (no shell). --remove FILE deletes FILE before
//   every run, untimed (an output left by the previous run would otherwise be freed inside the
//   next one's timing). A command that exits non-zero stops everything with its status.
//   Output: a Markdown table, then the load average before and after and the machine.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "machine_info.hpp"

namespace {

struct Command {
  std::string label;
  std::vector<std::string> argv;
  std::vector<double> wall_ms, user_ms, sys_ms, faults;
};

struct Sample {
  double wall_ms, user_ms, sys_ms, faults;
};



Sample run(const Command& c, const std::vector<std::string>& remove) {
  for (const std::string& f : remove) std::remove(f.c_str());
  std::vector<char*> argv;
  for (const std::string& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout)) _exit(126);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "in_turn: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "in_turn: %s failed (status %d)\n", c.label.c_str(), status);
    std::exit(1);
  }
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
  return {wall, ms(usage.ru_utime), ms(usage.ru_stime), static_cast<double>(usage.ru_minflt)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x >= 100 ? "%.0f" : x >= 10 ? "%.1f" : "%.2f", x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7, warmup = 1;
  std::vector<std::string> remove;
  std::vector<Command> commands;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--rounds" || a == "--warmup" || a == "--remove") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--rounds") rounds = std::max(1, std::atoi(v.c_str()));
      else if (a == "--warmup") warmup = std::max(0, std::atoi(v.c_str()));
      else remove.push_back(v);
      continue;
    }
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr, "in_turn: expected LABEL=COMMAND, got \"%s\"\n", a.c_str());
      return 2;
    }
    Command c;
    c.label = a.substr(0, eq);
    std::istringstream words(a.substr(eq + 1));
    for (std::string w; words >> w;) c.argv.push_back(w);
    if (c.argv.empty()) {
      std::fprintf(stderr, "in_turn: empty command for %s\n", c.label.c_str());
      return 2;
    }
    commands.push_back(std::move(c));
  }
  if (commands.empty()) {
    std::fprintf(stderr, "usage: in_turn [--rounds N] [--warmup N] [--remove FILE]... LABEL=COMMAND ...\n");
    return 2;
  }
  const std::string load_before = cg::bench::load_average();
  for (int w = 0; w < warmup; ++w)
    for (const Command& c : commands) run(c, remove);
  for (int r = 0; r < rounds; ++r)
    for (Command& c : commands) {
      const Sample s = run(c, remove);
      c.wall_ms.push_back(s.wall_ms), c.user_ms.push_back(s.user_ms), c.sys_ms.push_back(s.sys_ms);
      c.faults.push_back(s.faults);
    }
  const std::string load_after = cg::bench::load_average();

  const Command& base = commands.front();
  std::printf("| command | wall ms (median) | user ms | sys ms | page faults | time / %s (median, min-max) | "
              "CPU time / %s (median) |\n",
              base.label.c_str(), base.label.c_str());
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Command& c : commands) {
    std::vector<double> ratio, cpu_ratio;
    for (int r = 0; r < rounds; ++r) {
      ratio.push_back(c.wall_ms[r] / base.wall_ms[r]);
      const double base_cpu = base.user_ms[r] + base.sys_ms[r];
      if (base_cpu > 0) cpu_ratio.push_back((c.user_ms[r] + c.sys_ms[r]) / base_cpu);
    }
    const auto [lo, hi] = std::minmax_element(ratio.begin(), ratio.end());
    std::printf("| %s | %s | %s | %s | %.0f | %s (%s-%s) | %s |\n", c.label.c_str(), number(median(c.wall_ms)).c_str(),
                number(median(c.user_ms)).c_str(), number(median(c.sys_ms)).c_str(), median(c.faults),
                number(median(ratio)).c_str(), number(*lo).c_str(), number(*hi).c_str(),
                cpu_ratio.empty() ? "-" : number(median(cpu_ratio)).c_str());
  }
  std::printf("\n%d rounds in turn after %d warm-up; load average %s before, %s after; %s\n", rounds, warmup,
              load_before.c_str(), load_after.c_str(), cg::bench::machine().c_str());
  return 0;
}
