#include "core/io/field_csv.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/io/mesh_file.h"

namespace unfurl {

void write_fields_csv(const std::string& path, const std::string& index_name, const std::vector<std::string>& names,
                      const std::vector<Eigen::VectorXd>& columns) {
  write_file_bytes(path, fields_csv_text(path, index_name, names, columns));
}

std::string fields_csv_text(const std::string& path, const std::string& index_name,
                            const std::vector<std::string>& names, const std::vector<Eigen::VectorXd>& columns) {
  if (names.size() != columns.size())
    throw InvalidInput(error_message(path, "one field name per column is needed"));
  const Eigen::Index n = columns.empty() ? 0 : columns.front().size();
  for (const Eigen::VectorXd& c : columns)
    if (c.size() != n) throw InvalidInput(error_message(path, "field columns differ in length"));
  std::ostringstream out;
  out << index_name;
  for (const std::string& name : names) out << ',' << name;
  out << '\n';
  out.precision(9);
  for (Eigen::Index r = 0; r < n; ++r) {
    out << r;
    for (const Eigen::VectorXd& c : columns) {
      out << ',';
      if (std::isnan(c[r])) out << "nan";
      else out << c[r];
    }
    out << '\n';
  }
  return std::move(out).str();
}

}  // namespace unfurl
