#include "server/log/igzip_writer.h"

#include <isa-l/igzip_lib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace pg::server {
namespace {

// Input is staged and compressed in chunks: a game log arrives a line (a few KB) at a time.
constexpr std::size_t kStageBytes = 256 * 1024;
constexpr std::size_t kOutputBytes = 256 * 1024;
constexpr unsigned kLevel = 1;

}  // namespace

IgzipWriter::IgzipWriter() = default;

IgzipWriter::~IgzipWriter() { close(); }

std::optional<std::string> IgzipWriter::open(const std::string& path) {
  close();
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) return std::strerror(errno);
  stream_ = std::make_unique<isal_zstream>();
  isal_deflate_init(stream_.get());
  level_buffer_.resize(ISAL_DEF_LVL1_DEFAULT);
  stream_->level = kLevel;
  stream_->level_buf = level_buffer_.data();
  stream_->level_buf_size = static_cast<std::uint32_t>(level_buffer_.size());
  stream_->gzip_flag = IGZIP_GZIP;
  stream_->flush = NO_FLUSH;
  staged_.resize(kStageBytes);
  staged_size_ = 0;
  output_.resize(kOutputBytes);
  failed_ = false;
  return std::nullopt;
}

void IgzipWriter::write(std::string_view text) {
  if (!file_) return;
  while (!text.empty()) {
    const std::size_t n = std::min(text.size(), staged_.size() - staged_size_);
    std::memcpy(staged_.data() + staged_size_, text.data(), n);
    staged_size_ += n;
    text.remove_prefix(n);
    if (staged_size_ == staged_.size()) compressStaged(false);
  }
}

void IgzipWriter::compressStaged(bool last) {
  isal_zstream& s = *stream_;
  s.next_in = staged_.data();
  s.avail_in = static_cast<std::uint32_t>(staged_size_);
  s.end_of_stream = last ? 1 : 0;
  // Until all input is taken and, the last time, the trailer is written.
  while (!failed_) {
    s.next_out = output_.data();
    s.avail_out = static_cast<std::uint32_t>(output_.size());
    if (isal_deflate(&s) != COMP_OK) failed_ = true;
    writeOutput();
    const bool done = last ? s.internal_state.state == ZSTATE_END : s.avail_in == 0;
    if (done) break;
  }
  staged_size_ = 0;
}

void IgzipWriter::writeOutput() {
  const std::size_t n = output_.size() - stream_->avail_out;
  if (n > 0 && std::fwrite(output_.data(), 1, n, file_) != n) failed_ = true;
}

bool IgzipWriter::close() {
  if (!file_) return true;
  compressStaged(true);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  stream_.reset();
  return closed && !failed_;
}

}  // namespace pg::server
