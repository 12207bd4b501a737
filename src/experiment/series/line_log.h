#pragma once
// Several series writing progress to one stream at the same time (table1 plays its evaluations
// beside its learning games): each gets a LineLog, which hands the shared stream whole lines only,
// under one lock, each led by the series' label ("learn: ", "eval N=5: ").
#include <memory>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>

namespace pg::experiment {

// The stream and the lock that LineLogs share.
struct SharedLog {
  explicit SharedLog(std::ostream& stream) : out(stream) {}
  std::ostream& out;
  std::mutex mutex;
};

class LineLog : public std::ostream {
 public:
  LineLog(SharedLog& shared, std::string label);
  ~LineLog() override;

 private:
  class Buffer : public std::streambuf {
   public:
    Buffer(SharedLog& shared, std::string label) : shared_(shared), label_(std::move(label)) {}
    void flushPartial();

   protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;

   private:
    void emitLine();
    SharedLog& shared_;
    std::string label_;
    std::string line_;
  };
  std::unique_ptr<Buffer> buffer_;
};

}  // namespace pg::experiment
