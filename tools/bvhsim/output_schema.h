// output_schema.h: every output file's fields in one registry (bvhsim/stats/schema.h): the
// timing model's and the renderers' shapes, and the CLI's own documents (bvhsim timing --json).
// `bvhsim schema` writes it as docs/schema.json.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bvhsim/stats/schema.h"

namespace bvhsim::cli {

/// The registry with every shape (built once).
const stats::Registry& output_registry();

/// {file name, shape}: the files the schema describes ("stats.json" -> "RenderStats", ...).
const std::vector<std::pair<std::string, std::string>>& output_documents();

/// The shape of a file by its name (its last path part), or "" when none is registered.
std::string document_shape(const std::string& path);

}  // namespace bvhsim::cli
