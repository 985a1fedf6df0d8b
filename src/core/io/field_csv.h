#pragma once
/// Per-triangle or per-vertex scalar fields as a CSV side file, for heat maps in other tools:
/// a header `face,<name>,<name>...` (or `vertex,...`), then one row per element with its index and
/// values; undefined values are written as `nan`. Field names and ranges: scalar_fields.h.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace unfurl {

/// Writes the columns (each with one value per element) under `index_name` ("face" or "vertex").
/// Throws InvalidInput if the columns differ in length or the names do not match them, IoError
/// naming the file if it cannot be written.
void write_fields_csv(const std::string& path, const std::string& index_name, const std::vector<std::string>& names,
                      const std::vector<Eigen::VectorXd>& columns);

/// The text write_fields_csv writes, in memory; `name` (the file or "-") appears in the errors.
std::string fields_csv_text(const std::string& name, const std::string& index_name,
                            const std::vector<std::string>& names, const std::vector<Eigen::VectorXd>& columns);

}  // namespace unfurl
