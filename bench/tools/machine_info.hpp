#pragma once
// What every benchmark prints with its figures: the load average and the machine.
#include <unistd.h>

#include <fstream>
#include <string>

namespace cg::bench {

// The three load averages of /proc/loadavg ("1.20 0.95 0.80"), or "" where there is none.
inline std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

// The CPU's model name and how many CPUs are online.
inline std::string machine() {
  std::ifstream f("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " CPUs online";
}

}  // namespace cg::bench
