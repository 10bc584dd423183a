// raw_write: the floor for the generator benchmark: writes BYTES bytes to FILE as fast as this
// machine takes them (write(2) of one 1 MiB block, filled once, again and again, to a temporary
// name, then renamed into place as the generator does). Compared with `generator` writing a file
// of the same size, it says what share of the file system's speed the formatting leaves.
//
// Usage: raw_write BYTES FILE
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: raw_write BYTES FILE\n");
    return 2;
  }
  unsigned long long left = std::strtoull(argv[1], nullptr, 10);
  const std::string path = argv[2], temp = path + ".tmp";
  std::vector<char> block(std::size_t{1} << 20, 'x');
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return 1;
  while (left > 0) {
    const std::size_t n = left < block.size() ? static_cast<std::size_t>(left) : block.size();
    if (::write(fd, block.data(), n) != static_cast<ssize_t>(n)) return 1;
    left -= n;
  }
  if (::close(fd) != 0 || std::rename(temp.c_str(), path.c_str()) != 0) return 1;
  return 0;
}
