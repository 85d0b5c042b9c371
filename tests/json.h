// The tests read --explain-json's files with the runtime's JSON reader.
#pragma once

#include "../common/base/json.h"

namespace lltest {
using ll::Json;
using ll::JsonReader;
using ll::parse_json;
}  // namespace lltest
