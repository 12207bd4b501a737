#include "server/log/log_output.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace pg::server {
namespace {

// zlib's default buffer is 8 KB; a larger one means fewer deflate calls and writes per game.
constexpr unsigned kGzBufferBytes = 256 * 1024;

gzFile asGz(void* file) { return static_cast<gzFile>(file); }

}  // namespace

LogOutput::~LogOutput() { close(); }

std::optional<std::string> LogOutput::open(const std::string& path, int level) {
  close();
  if (level <= 0) {
    plain_ = std::fopen(path.c_str(), "w");
    if (!plain_) return std::strerror(errno);
    return std::nullopt;
  }
  if (level == 1) return igzip_.open(path);
  const std::string mode = "wb" + std::to_string(level > 9 ? 9 : level);
  errno = 0;
  gzFile file = gzopen(path.c_str(), mode.c_str());
  if (!file) return errno ? std::strerror(errno) : "zlib could not start";
  gzbuffer(file, kGzBufferBytes);
  gz_ = file;
  return std::nullopt;
}

void LogOutput::write(std::string_view text) {
  if (plain_) std::fwrite(text.data(), 1, text.size(), plain_);
  else if (igzip_.isOpen()) igzip_.write(text);
  else if (gz_ && !text.empty()) gzwrite(asGz(gz_), text.data(), static_cast<unsigned>(text.size()));
}

void LogOutput::put(char c) {
  if (plain_) std::fputc(c, plain_);
  else if (igzip_.isOpen()) igzip_.write(std::string_view(&c, 1));
  else if (gz_) gzputc(asGz(gz_), c);
}

bool LogOutput::close() {
  bool ok = true;
  if (plain_) {
    // A write that failed earlier (a full disk) leaves only the error flag behind.
    const bool written = std::ferror(plain_) == 0;
    ok = std::fclose(plain_) == 0 && written;
  }
  if (gz_) ok = gzclose(asGz(gz_)) == Z_OK;
  if (igzip_.isOpen()) ok = igzip_.close();
  plain_ = nullptr;
  gz_ = nullptr;
  return ok;
}

}  // namespace pg::server
