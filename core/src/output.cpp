#include "tbeam/core/output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "tbeam/core/error.hpp"

namespace tbeam {

std::string format_exact(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  if (path == "-") {
    writer(std::cout);
    std::cout.flush();
    return;
  }
  const std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("--csv", "cannot open '" + tmp + "' for writing");
    writer(out);
    out.flush();
    if (!out) throw std::runtime_error("write to '" + tmp + "' failed");
    out.close();
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void CsvTable::add_row(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error(fmt::format("CsvTable: row has {} values, table has {} columns",
                                       row.size(), columns_.size()));
  data_.insert(data_.end(), row.begin(), row.end());
}

void CsvTable::write(std::ostream& out) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << '\n';
  const std::size_t nc = columns_.size();
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < nc; ++c) out << (c ? "," : "") << format_exact(data_[r * nc + c]);
    out << '\n';
  }
}

void CsvTable::write(const std::string& path) const {
  write_atomically(path, [this](std::ostream& out) { write(out); });
}

}  // namespace tbeam
