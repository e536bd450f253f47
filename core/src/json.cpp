#include "tbeam/core/json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"

namespace tbeam {
namespace {

/// A scalar as JSON text; a string's bytes that are not UTF-8 become U+FFFD
/// (core/text.hpp: a report names a file as best it can, and stays JSON).
std::string text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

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
        out << (first ? "" : ",\n") << pad << text(nlohmann::json(it.key())) << ": ";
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
      out << text(j);
  }
}

}  // namespace

std::string dump_exact(const nlohmann::json& j, int indent) {
  std::ostringstream out;
  write(out, j, indent, 0);
  out << "\n";
  return out.str();
}

nlohmann::json parse_json_text(const std::string& text, const std::string& field,
                               const std::string& where, int max_depth) {
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(field, fmt::format("{} is not JSON: a NUL byte at offset {}", where, nul));
  bool too_deep = false;
  const nlohmann::json::parser_callback_t depth = [&](int d, nlohmann::json::parse_event_t,
                                                      nlohmann::json&) {
    too_deep = too_deep || d > max_depth;
    return !too_deep;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, depth, true);  // strict: nothing may follow the value
  } catch (const nlohmann::json::exception& e) {   // parse_error, out_of_range (number overflow)
    throw InputError(field, fmt::format("{} is not JSON: {}", where, e.what()));
  }
  if (too_deep)
    throw InputError(field, fmt::format("{} is not JSON tbeam reads: nested deeper than {} levels",
                                        where, max_depth));
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string text = dump_exact(j);
  write_output(path, [&](std::ostream& o) { o << text; });
}

}  // namespace tbeam
