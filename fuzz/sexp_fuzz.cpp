// Fuzz target: the S-expression reader and the parameter reader on arbitrary bytes. Any crash,
// sanitizer report or escaping exception is a bug; a parse error is the expected answer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/params/param_io.h"
#include "common/sexp/sexp_reader.h"

namespace {

// Touches every node so that the sanitizers see every offset the reader produced.
std::size_t walk(pg::sexp::Node node, int depth) {
  std::size_t n = 1;
  if (node.isList()) {
    for (pg::sexp::Node child : node) n += walk(child, depth + 1);
    n += node.head().size() + node.size();
  } else {
    n += node.text().size() + (node.toDouble() ? 1 : 0) + (node.toInt() ? 1 : 0);
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static pg::sexp::Document doc;  // reused, as a receive loop reuses it
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto err = doc.parse(text)) {
    if (err->position > size) __builtin_trap();
    return 0;
  }
  volatile std::size_t sink = walk(doc.root(), 0);
  (void)sink;
  pg::ParamDiagnostics diags;
  for (pg::sexp::Node top : doc.root()) {
    if (top.head() == "server_param") {
      pg::ServerParam sp;
      (void)pg::readServerParam(sp, top, diags);
    } else if (top.head() == "player_type") {
      pg::PlayerType t;
      (void)pg::readPlayerType(t, top, diags);
    }
  }
  return 0;
}
