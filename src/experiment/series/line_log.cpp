#include "experiment/series/line_log.h"

namespace pg::experiment {

LineLog::LineLog(SharedLog& shared, std::string label)
    : std::ostream(nullptr), buffer_(std::make_unique<Buffer>(shared, std::move(label))) {
  rdbuf(buffer_.get());
}

LineLog::~LineLog() { buffer_->flushPartial(); }

void LineLog::Buffer::emitLine() {
  const std::lock_guard lock(shared_.mutex);
  shared_.out << label_ << line_ << std::flush;
  line_.clear();
}

void LineLog::Buffer::flushPartial() {
  if (line_.empty()) return;
  line_ += '\n';
  emitLine();
}

LineLog::int_type LineLog::Buffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  line_ += traits_type::to_char_type(c);
  if (traits_type::to_char_type(c) == '\n') emitLine();
  return c;
}

std::streamsize LineLog::Buffer::xsputn(const char* s, std::streamsize n) {
  for (std::streamsize i = 0; i < n; ++i) overflow(traits_type::to_int_type(s[i]));
  return n;
}

}  // namespace pg::experiment
