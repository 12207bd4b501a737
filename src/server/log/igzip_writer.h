#pragma once
// A gzip file written by ISA-L's igzip at its fastest level: for a game log about five times less
// CPU than zlib's level 1 (0.04 s against 0.22 s for a 22.7 MB .rcg on the development machine) and
// a tenth smaller (5.4 MB against 5.9 MB). The file is ordinary gzip; zlib and gunzip read it.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct isal_zstream;

namespace pg::server {

class IgzipWriter {
 public:
  IgzipWriter();
  ~IgzipWriter();
  IgzipWriter(const IgzipWriter&) = delete;
  IgzipWriter& operator=(const IgzipWriter&) = delete;

  // The reason (strerror) when the file cannot be created.
  std::optional<std::string> open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  void write(std::string_view text);
  // Compresses what is left, writes the gzip trailer and closes; false when anything failed.
  bool close();

 private:
  // Compresses the staged input (the last time with end_of_stream) and writes the output.
  void compressStaged(bool last);
  void writeOutput();

  std::FILE* file_ = nullptr;
  std::unique_ptr<isal_zstream> stream_;
  std::vector<unsigned char> level_buffer_;
  std::vector<unsigned char> staged_;  // input waiting to be compressed
  std::size_t staged_size_ = 0;
  std::vector<unsigned char> output_;
  bool failed_ = false;
};

}  // namespace pg::server
