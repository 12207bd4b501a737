#pragma once
// Turns one server datagram into a SensorMessage. One parser per connection: it keeps a single
// sexp::Document whose buffers are reused, so a running client does not allocate per token.
// Bad input never throws or crashes; it gives a MalformedMessage with the reason.
#include <string_view>

#include "common/params/param_table.h"
#include "common/sexp/sexp_reader.h"
#include "worldmodel/sensor_messages.h"

namespace pg {

class SensorParser {
 public:
  SensorParser() = default;
  // `datagram` may end in NUL bytes. Parameter messages start from the defaults in `base_*`
  // so that a type message that lacks v18/v19 fields still gives sensible values.
  SensorMessage parse(std::string_view datagram);
  // Hands a message back once it has been used, so that the next see is read into its lists
  // (steady state: no allocation per see). Optional; any other message is simply dropped.
  void recycle(SensorMessage&& used);

  // Unknown server/player parameters seen so far (reported once each).
  const ParamDiagnostics& diagnostics() const { return diagnostics_; }

 private:
  sexp::Document document_;
  VisualObservation spare_see_;
  ParamDiagnostics diagnostics_;
};

// The individual readers, exposed for tests; each takes the message's top node.
SensorMessage parseSee(sexp::Node message);
SensorMessage parseSee(sexp::Node message, VisualObservation&& reuse);  // reads into reuse's lists
SensorMessage parseSenseBody(sexp::Node message);
SensorMessage parseHear(sexp::Node message);
RefereeEvent decodeRefereeMessage(std::string_view word);

}  // namespace pg
