#include "tbeam/core/json.hpp"

#include <cmath>
#include <sstream>

#include "tbeam/core/output.hpp"

namespace tbeam {
namespace {

void write(std::ostringstream& out, const nlohmann::json& j, int indent, int depth) {
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string end_pad(static_cast<std::size_t>(indent * depth), ' ');
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      if (j.empty()) {
        out << "{}";
        return;
      }
      out << "{\n";
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        out << (first ? "" : ",\n") << pad << nlohmann::json(it.key()).dump() << ": ";
        write(out, it.value(), indent, depth + 1);
        first = false;
      }
      out << "\n" << end_pad << "}";
      return;
    }
    case nlohmann::json::value_t::array: {
      if (j.empty()) {
        out << "[]";
        return;
      }
      out << "[";
      bool first = true;
      for (const auto& v : j) {
        out << (first ? "" : ", ");
        write(out, v, indent, depth + 1);
        first = false;
      }
      out << "]";
      return;
    }
    case nlohmann::json::value_t::number_float: {
      const double x = j.get<double>();
      out << (std::isfinite(x) ? format_exact(x) : std::string("null"));
      return;
    }
    default:
      out << j.dump();
  }
}

}  // namespace

std::string dump_exact(const nlohmann::json& j, int indent) {
  std::ostringstream out;
  write(out, j, indent, 0);
  out << "\n";
  return out.str();
}

void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string text = dump_exact(j);
  write_output(path, [&](std::ostream& o) { o << text; });
}

}  // namespace tbeam
