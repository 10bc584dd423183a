#pragma once
// Reading the files a user names, with the bounds every reader of user input keeps. New readers
// (formats, importers, live reload) open files through these rather than fopen or ifstream:
//  - Only regular files are read. A folder, a named pipe (FIFO), a device or a socket is refused
//    with a message saying which it is; opening never blocks, so a FIFO with no writer cannot
//    hang a reader, and /dev/zero cannot fill memory.
//  - A reader states its limit: a file larger than it is refused from its size, before anything is
//    read; one that grows past it while being read is refused then.
//  - Every failure is a cg::UserError naming the path.
// Nothing is kept between calls: reading the same file again and again (live reload) is safe.
#include <cstdint>
#include <string>
#include <string_view>

namespace cg {

inline constexpr std::uint64_t kNoSizeLimit = ~std::uint64_t{0};
// The limit of read_file() when none is given: far beyond any hand-written scene, patch or script.
inline constexpr std::uint64_t kDefaultTextLimit = std::uint64_t{64} << 20;

// A regular file opened for reading.
class InputFile {
 public:
  // `what` names the file's role in messages ("scene file", "texture"). Throws UserError naming
  // the path when it is missing or unreadable, is not a regular file, or is larger than max_bytes.
  InputFile(const std::string& path, std::string_view what, std::uint64_t max_bytes = kNoSizeLimit);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // The file's size when it was opened.
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // Reads up to `n` bytes at the current position into `out`; returns how many (0 at the end).
  // Throws UserError on a read error, or when the file has grown past max_bytes.
  std::size_t read(void* out, std::size_t n);
  // The rest of the file from the current position (the whole file when nothing was read yet).
  std::string read_all();
  // Reads up to `n` bytes at `offset` without moving the position (for header sniffing).
  std::size_t read_at(std::uint64_t offset, void* out, std::size_t n) const;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::uint64_t limit_ = kNoSizeLimit;
  std::uint64_t position_ = 0;
};

// The whole of a regular file, refused above `max_bytes` ("scene.xml: the scene file is
// 2.0 GiB; the limit is 64 MiB"). `what` as for InputFile.
std::string read_file(const std::string& path, std::uint64_t max_bytes = kDefaultTextLimit,
                      std::string_view what = "file");

// The files a program read, so that it never writes over one. Once record_inputs_read() has
// been called, every file an InputFile opens (read_file too: every reader of the toolchain, a
// glTF's buffers and images, an OBJ's material library) is remembered by identity (device and
// inode), and input_read_as() recognises it through any name: a link, a hard link, another
// spelling. Remembered for the life of the process (a reload reads the same files again: each
// is kept once). Safe from several threads.
void record_inputs_read();
// What `path` was read as ("the material library lib.mtl"), when it is a file this process read
// since record_inputs_read(); empty otherwise (and for a path that does not exist).
std::string input_read_as(const std::string& path);

// What a file mode (stat's st_mode) is, in words, when it is not a regular file: "a folder",
// "a named pipe (FIFO)", "a character device", "a block device", "a socket"; empty for a regular
// file.
std::string non_regular_kind(unsigned mode);
// 1536 -> "1.5 KiB"; bytes below 1 KiB as "123 bytes".
std::string human_bytes(std::uint64_t bytes);

}  // namespace cg
