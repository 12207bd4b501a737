#pragma once
// The fast path of SensorParser for the see messages the server sends (see see_scanner.cpp).
#include <optional>
#include <string_view>

#include "worldmodel/sensor_messages.h"

namespace pg {

// Reads `text` (one see, trailing NULs removed) into `out`, reusing its lists, and returns true, when
// it is a see that parseSee reads without error; then `out` equals parseSee's result. Returns false
// for everything else, leaving `out` in some state for the caller to read the text the generic way.
bool scanSee(std::string_view text, VisualObservation& out);

// landmarkIndex(), found by a hash of the name; `hint` is set to the index after the one found (a
// see lists its flags in the table's emission order), as when the table was searched from it on.
// Names are unique, so the answer is the same.
std::optional<int> landmarkIndexFrom(std::string_view name, int& hint);

}  // namespace pg
