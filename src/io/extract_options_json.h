// Internal to src/io: ExtractOptions as skeleton.json's "options" object, grouped as the struct is
// (extract_options.h), each field under its own name: {"reference": 0, "threads": 0, "source": {...},
// "constraints": {"harmonic": {...}, ...}, ..., "refine": {"enabled": true, "fit": {...}}}. Enums are written
// by name. Used by write_skeleton.cpp and read_skeleton.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include "hskel/skeleton/extract_options.h"
#include "json_fields.h"

namespace hskel::io_detail {

nlohmann::json extract_options_json(const ExtractOptions& options);

// The options object at `place` read back: every field is required (the object is the writer's). Throws
// IoError naming the field when one is missing or of the wrong type, or an enum's name is unknown.
ExtractOptions read_extract_options(const nlohmann::json& object, const JsonPlace& place);

}  // namespace hskel::io_detail
