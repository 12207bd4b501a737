#pragma once
// The fast path of SensorParser for sense_body messages (see body_scanner.cpp).
#include <string_view>

#include "worldmodel/sensor_messages.h"

namespace pg {

// Reads `text` (one sense_body, trailing NULs removed) into `out` and returns true when it is a
// sense_body that parseSenseBody reads without error and without entries unknown here; then `out`
// equals parseSenseBody's result. Returns false for everything else (read it the generic way).
bool scanSenseBody(std::string_view text, BodySense& out);

// Its two ways, separately for the tests. scanSenseBodyLayout reads only the exact protocol-19 layout
// (and declines the rest, even when it is fine); scanSenseBodyEntries reads the known entries in any
// order and spacing. scanSenseBody is the first, else the second.
bool scanSenseBodyLayout(std::string_view text, BodySense& out);
bool scanSenseBodyEntries(std::string_view text, BodySense& out);

}  // namespace pg
